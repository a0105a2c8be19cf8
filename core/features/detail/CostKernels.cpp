#include "features/detail/CostKernels.h"

#include <immintrin.h>

namespace md::features::detail {

namespace {

// GCC fuses a separate multiply and add into an FMA when the target has one;
// fp-contract=off keeps the scalar rounding (clang never fuses intrinsics).
#if defined(__clang__)
#define MD_NO_CONTRACT
#else
#define MD_NO_CONTRACT optimize("fp-contract=off"),
#endif

namespace sse2 {
#define MD_KERNEL __attribute__((MD_NO_CONTRACT target("sse2")))
struct V {
  using T = __m128d;
  static constexpr int W = 2;
  MD_KERNEL static T zero() { return _mm_setzero_pd(); }
  MD_KERNEL static T set1(double x) { return _mm_set1_pd(x); }
  template <bool Partial>
  MD_KERNEL static T load(const double* p, int n) {
    if constexpr (Partial) {
      (void)n;  // n == 1
      return _mm_load_sd(p);
    } else {
      return _mm_loadu_pd(p);
    }
  }
  template <bool Partial>
  MD_KERNEL static void store(double* p, T v, int) {
    if constexpr (Partial)
      _mm_store_sd(p, v);
    else
      _mm_storeu_pd(p, v);
  }
  MD_KERNEL static T add(T a, T b) { return _mm_add_pd(a, b); }
  MD_KERNEL static T sub(T a, T b) { return _mm_sub_pd(a, b); }
  MD_KERNEL static T mul(T a, T b) { return _mm_mul_pd(a, b); }
  MD_KERNEL static T sqrt(T a) { return _mm_sqrt_pd(a); }
  MD_KERNEL static T abs(T a) { return _mm_andnot_pd(_mm_set1_pd(-0.0), a); }
};
#include "features/detail/CostKernelBody.inc"
#undef MD_KERNEL
}  // namespace sse2

namespace avx2 {
#define MD_KERNEL __attribute__((MD_NO_CONTRACT target("avx2")))
struct V {
  using T = __m256d;
  static constexpr int W = 4;
  MD_KERNEL static __m256i mask(int n) {
    return _mm256_cmpgt_epi64(_mm256_set1_epi64x(n), _mm256_setr_epi64x(0, 1, 2, 3));
  }
  MD_KERNEL static T zero() { return _mm256_setzero_pd(); }
  MD_KERNEL static T set1(double x) { return _mm256_set1_pd(x); }
  template <bool Partial>
  MD_KERNEL static T load(const double* p, int n) {
    if constexpr (Partial)
      return _mm256_maskload_pd(p, mask(n));
    else
      return _mm256_loadu_pd(p);
  }
  template <bool Partial>
  MD_KERNEL static void store(double* p, T v, int n) {
    if constexpr (Partial)
      _mm256_maskstore_pd(p, mask(n), v);
    else
      _mm256_storeu_pd(p, v);
  }
  MD_KERNEL static T add(T a, T b) { return _mm256_add_pd(a, b); }
  MD_KERNEL static T sub(T a, T b) { return _mm256_sub_pd(a, b); }
  MD_KERNEL static T mul(T a, T b) { return _mm256_mul_pd(a, b); }
  MD_KERNEL static T sqrt(T a) { return _mm256_sqrt_pd(a); }
  MD_KERNEL static T abs(T a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
};
#include "features/detail/CostKernelBody.inc"
#undef MD_KERNEL
}  // namespace avx2

namespace avx512 {
#define MD_KERNEL __attribute__((MD_NO_CONTRACT target("avx512f,avx512dq")))
struct V {
  using T = __m512d;
  static constexpr int W = 8;
  MD_KERNEL static __mmask8 mask(int n) { return static_cast<__mmask8>((1u << n) - 1u); }
  MD_KERNEL static T zero() { return _mm512_setzero_pd(); }
  MD_KERNEL static T set1(double x) { return _mm512_set1_pd(x); }
  template <bool Partial>
  MD_KERNEL static T load(const double* p, int n) {
    if constexpr (Partial)
      return _mm512_maskz_loadu_pd(mask(n), p);
    else
      return _mm512_loadu_pd(p);
  }
  template <bool Partial>
  MD_KERNEL static void store(double* p, T v, int n) {
    if constexpr (Partial)
      _mm512_mask_storeu_pd(p, mask(n), v);
    else
      _mm512_storeu_pd(p, v);
  }
  MD_KERNEL static T add(T a, T b) { return _mm512_add_pd(a, b); }
  MD_KERNEL static T sub(T a, T b) { return _mm512_sub_pd(a, b); }
  MD_KERNEL static T mul(T a, T b) { return _mm512_mul_pd(a, b); }
  // The masked form: GCC 12 warns about the undefined pass-through of the plain one.
  MD_KERNEL static T sqrt(T a) { return _mm512_maskz_sqrt_pd(static_cast<__mmask8>(0xFF), a); }
  MD_KERNEL static T abs(T a) { return _mm512_andnot_pd(_mm512_set1_pd(-0.0), a); }
};
#include "features/detail/CostKernelBody.inc"
#undef MD_KERNEL
}  // namespace avx512

#undef MD_NO_CONTRACT

bool supports(Isa isa) {
  switch (isa) {
    case Isa::Sse2:
      return true;  // part of x86-64
    case Isa::Avx2:
      return __builtin_cpu_supports("avx2");
    case Isa::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  }
  return false;
}

}  // namespace

std::string_view isaName(Isa isa) {
  switch (isa) {
    case Isa::Sse2:
      return "sse2";
    case Isa::Avx2:
      return "avx2";
    case Isa::Avx512:
      return "avx512";
  }
  return "?";
}

std::vector<Isa> availableIsas() {
  std::vector<Isa> out;
  for (Isa i : {Isa::Sse2, Isa::Avx2, Isa::Avx512})
    if (supports(i)) out.push_back(i);
  return out;
}

Isa bestIsa() {
  static const Isa best = availableIsas().back();
  return best;
}

RowKernel rowKernel(Isa isa) {
  switch (isa) {
    case Isa::Avx512:
      return &avx512::fillRow;
    case Isa::Avx2:
      return &avx2::fillRow;
    case Isa::Sse2:
      break;
  }
  return &sse2::fillRow;
}

}  // namespace md::features::detail
