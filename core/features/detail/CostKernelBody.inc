// The row kernel of CostKernels.h for one instruction set, included by
// CostKernels.cpp inside a namespace that defines V (the vector type and its
// operations) and MD_KERNEL (the function attributes of that instruction set).
// No FMA anywhere: products and sums round as in the scalar definition, so
// every instruction set gives the same bits.

// x_k for one vector of columns: |a - b(j)| for C == 1, the Euclidean norm of
// a - b(j) for C == 3.
template <int C, bool Partial>
MD_KERNEL inline V::T markerValue(const KernelTerm& t, int k, const double* r, std::ptrdiff_t j,
                                  int n) {
  const double* b = t.tgt + static_cast<std::ptrdiff_t>(k) * C * t.tgt_stride + j;
  if constexpr (C == 1) {
    return V::abs(V::sub(V::template load<Partial>(b, n), V::set1(r[k])));
  } else {
    const V::T dx = V::sub(V::template load<Partial>(b, n), V::set1(r[3 * k]));
    const V::T dy = V::sub(V::template load<Partial>(b + t.tgt_stride, n), V::set1(r[3 * k + 1]));
    const V::T dz =
        V::sub(V::template load<Partial>(b + 2 * t.tgt_stride, n), V::set1(r[3 * k + 2]));
    return V::sqrt(V::add(V::add(V::mul(dx, dx), V::mul(dy, dy)), V::mul(dz, dz)));
  }
}

// Up to this many markers keep their x_k between the two passes of the
// variance; beyond, the second pass recomputes them.
constexpr int kKeep = 64;

template <int C, bool Partial>
MD_KERNEL inline V::T termCost(const KernelTerm& t, const double* ref, std::ptrdiff_t j, int n) {
  const int K = t.markers;
  const double* r = ref + t.ref_offset;
  V::T s1 = V::zero();
  if (!t.variance) {
    for (int k = 0; k < K; ++k) s1 = V::add(s1, markerValue<C, Partial>(t, k, r, j, n));
    return s1;
  }
  if (K == 0) return s1;
  V::T xs[kKeep];
  const bool keep = K <= kKeep;
  for (int k = 0; k < K; ++k) {
    const V::T x = markerValue<C, Partial>(t, k, r, j, n);
    if (keep) xs[k] = x;
    s1 = V::add(s1, x);
  }
  const V::T count = V::set1(static_cast<double>(K));
  const V::T mean = V::div(s1, count);
  V::T s2 = V::zero();
  for (int k = 0; k < K; ++k) {
    const V::T d = V::sub(keep ? xs[k] : markerValue<C, Partial>(t, k, r, j, n), mean);
    s2 = V::add(s2, V::mul(d, d));
  }
  return V::div(s2, count);
}

template <bool Partial>
MD_KERNEL inline void block(const KernelTerm* terms, int nterms, const double* ref,
                            std::ptrdiff_t j, int n, double* out) {
  V::T total = V::zero();
  for (int q = 0; q < nterms; ++q) {
    const KernelTerm& t = terms[q];
    const V::T c =
        t.comps == 3 ? termCost<3, Partial>(t, ref, j, n) : termCost<1, Partial>(t, ref, j, n);
    // A single term of weight 1 is its cost exactly (no 0 + 1 * c rounding).
    if (nterms == 1 && t.weight == 1.0)
      total = c;
    else
      total = V::add(total, V::mul(V::set1(t.weight), c));
  }
  V::template store<Partial>(out, total, n);
}

MD_KERNEL void fillRow(const KernelTerm* terms, int nterms, const double* ref, std::ptrdiff_t j0,
                       std::ptrdiff_t len, double* out) {
  std::ptrdiff_t j = 0;
  for (; j + V::W <= len; j += V::W) block<false>(terms, nterms, ref, j0 + j, V::W, out + j);
  if (j < len) block<true>(terms, nterms, ref, j0 + j, static_cast<int>(len - j), out + j);
}
