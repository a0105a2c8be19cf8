// The vector loops behind features::LocalCostRows: one reference row against a
// run of target columns, every criterion term at once. Compiled once per
// instruction set (SSE2, AVX2 + FMA, AVX-512) and chosen at run time, so the
// program keeps running on any x86-64 while using the widest vectors the
// machine has (without -march: the build stays portable).
//
// Every column gets the same operation sequence whatever its position in the
// run (the tail of a run uses masked vector loads, not a scalar loop), so a
// cell's cost does not depend on how the caller cuts rows into pieces: the
// band, the tiles and the two passes of path recovery all see one value.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace md::features::detail {

// One criterion term of the local cost (Criterion.h): over its markers k,
//   x_k(j) = |a_k - b_k(j)|  (3 components: Euclidean norm; 1: absolute value)
// and the term is sum_k x_k (variance = false) or the population variance of
// the x_k, computed in two passes (mean, then mean square deviation) so it
// stays exact when the spread is tiny against the mean.
struct KernelTerm {
  int comps = 1;  // 3: positions (distance), 1: speed, acceleration or angle
  bool variance = false;
  double weight = 1.0;  // the term adds weight * cost (1 for a single criterion)
  int markers = 0;
  // Target values, component-major: component c of marker k at column j is
  // tgt[(k * comps + c) * tgt_stride + j].
  const double* tgt = nullptr;
  std::ptrdiff_t tgt_stride = 0;
  // Offset of this term's reference values a_k (markers * comps doubles, in
  // the order k * comps + c) within the reference row handed to the kernel.
  int ref_offset = 0;
};

// out[0 .. len) = sum over terms of weight * cost at columns j0 .. j0+len-1
// for the reference values `ref` of one row. No allocation, no shared state:
// callable from several threads at once.
using RowKernel = void (*)(const KernelTerm* terms, int nterms, const double* ref,
                           std::ptrdiff_t j0, std::ptrdiff_t len, double* out);

enum class Isa { Sse2, Avx2, Avx512 };
std::string_view isaName(Isa isa);
// The instruction sets this CPU (and OS) supports, narrowest first.
std::vector<Isa> availableIsas();
// The widest of availableIsas(); detected once.
Isa bestIsa();
RowKernel rowKernel(Isa isa);
inline RowKernel rowKernel() { return rowKernel(bestIsa()); }

}  // namespace md::features::detail
