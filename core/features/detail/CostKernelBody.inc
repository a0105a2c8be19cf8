// The row kernel of CostKernels.h for one instruction set, included by
// CostKernels.cpp inside a namespace that defines V (the vector type and its
// operations) and MD_KERNEL (the function attributes of that instruction set).
// No FMA anywhere: products and sums round as in the scalar definition, so
// every instruction set gives the same bits.

// x_k for one vector of columns from the broadcast reference values a[]:
// |a - b(j)| for C == 1, the Euclidean norm of a - b(j) for C == 3.
template <int C, bool Partial>
MD_KERNEL inline V::T markerValue(const double* b, std::ptrdiff_t stride, const V::T* a, int n) {
  if constexpr (C == 1) {
    return V::abs(V::sub(V::template load<Partial>(b, n), a[0]));
  } else {
    const V::T dx = V::sub(V::template load<Partial>(b, n), a[0]);
    const V::T dy = V::sub(V::template load<Partial>(b + stride, n), a[1]);
    const V::T dz = V::sub(V::template load<Partial>(b + 2 * stride, n), a[2]);
    return V::sqrt(V::add(V::add(V::mul(dx, dx), V::mul(dy, dy)), V::mul(dz, dz)));
  }
}

// Sum over the term's markers for U vectors of columns from j (U == 1 when
// Partial): the reference values are broadcast once per marker for all U.
template <int C, int U, bool Partial>
MD_KERNEL inline void termSum(const KernelTerm& t, const double* r, std::ptrdiff_t j, int n,
                              V::T* s) {
  for (int u = 0; u < U; ++u) s[u] = V::zero();
  for (int k = 0; k < t.markers; ++k) {
    V::T a[C];
    for (int c = 0; c < C; ++c) a[c] = V::set1(r[C * k + c]);
    const double* b = t.tgt + static_cast<std::ptrdiff_t>(k) * C * t.tgt_stride + j;
    for (int u = 0; u < U; ++u)
      s[u] = V::add(s[u], markerValue<C, Partial>(b + u * V::W, t.tgt_stride, a, n));
  }
}

// Up to this many markers keep their x_k between the two passes of the
// variance; beyond, the second pass recomputes them.
constexpr int kKeep = 32;

// x_k of marker k of the term for U vectors of columns from j.
template <int C, int U, bool Partial>
MD_KERNEL inline void termValues(const KernelTerm& t, const double* r, std::ptrdiff_t j, int n,
                                 int k, V::T* x) {
  V::T a[C];
  for (int c = 0; c < C; ++c) a[c] = V::set1(r[C * k + c]);
  const double* b = t.tgt + static_cast<std::ptrdiff_t>(k) * C * t.tgt_stride + j;
  for (int u = 0; u < U; ++u) x[u] = markerValue<C, Partial>(b + u * V::W, t.tgt_stride, a, n);
}

// Population variance over the term's markers for U vectors of columns:
// mean = sum / K, then the mean of the squared deviations (both as a product
// with 1 / K).
template <int C, int U, bool Partial>
MD_KERNEL inline void termVariance(const KernelTerm& t, const double* r, std::ptrdiff_t j, int n,
                                   V::T* out) {
  const int K = t.markers;
  for (int u = 0; u < U; ++u) out[u] = V::zero();
  if (K == 0) return;
  V::T xs[kKeep][U], x[U], s1[U], mean[U];
  const bool keep = K <= kKeep;
  for (int u = 0; u < U; ++u) s1[u] = V::zero();
  for (int k = 0; k < K; ++k) {
    termValues<C, U, Partial>(t, r, j, n, k, x);
    for (int u = 0; u < U; ++u) {
      if (keep) xs[k][u] = x[u];
      s1[u] = V::add(s1[u], x[u]);
    }
  }
  const V::T inv = V::set1(1.0 / K);
  for (int u = 0; u < U; ++u) mean[u] = V::mul(s1[u], inv);
  for (int k = 0; k < K; ++k) {
    if (keep)
      for (int u = 0; u < U; ++u) x[u] = xs[k][u];
    else
      termValues<C, U, Partial>(t, r, j, n, k, x);
    for (int u = 0; u < U; ++u) {
      const V::T d = V::sub(x[u], mean[u]);
      out[u] = V::add(out[u], V::mul(d, d));
    }
  }
  for (int u = 0; u < U; ++u) out[u] = V::mul(out[u], inv);
}

// U vectors of columns from j (U == 1 when Partial, n columns then).
template <int U, bool Partial>
MD_KERNEL inline void block(const KernelTerm* terms, int nterms, const double* ref,
                            std::ptrdiff_t j, int n, double* out) {
  V::T total[U], c[U];
  for (int u = 0; u < U; ++u) total[u] = V::zero();
  for (int q = 0; q < nterms; ++q) {
    const KernelTerm& t = terms[q];
    const double* r = ref + t.ref_offset;
    if (t.variance) {
      if (t.comps == 3)
        termVariance<3, U, Partial>(t, r, j, n, c);
      else
        termVariance<1, U, Partial>(t, r, j, n, c);
    } else if (t.comps == 3) {
      termSum<3, U, Partial>(t, r, j, n, c);
    } else {
      termSum<1, U, Partial>(t, r, j, n, c);
    }
    // A single term of weight 1 is its cost exactly (no 0 + 1 * c rounding).
    for (int u = 0; u < U; ++u)
      total[u] =
          nterms == 1 && t.weight == 1.0 ? c[u] : V::add(total[u], V::mul(V::set1(t.weight), c[u]));
  }
  for (int u = 0; u < U; ++u) V::template store<Partial>(out + u * V::W, total[u], n);
}

MD_KERNEL void fillRow(const KernelTerm* terms, int nterms, const double* ref, std::ptrdiff_t j0,
                       std::ptrdiff_t len, double* out) {
  constexpr int U = 4;  // vectors per step: broadcasts shared, four sums in flight
  std::ptrdiff_t j = 0;
  for (; j + U * V::W <= len; j += U * V::W)
    block<U, false>(terms, nterms, ref, j0 + j, V::W, out + j);
  for (; j + V::W <= len; j += V::W) block<1, false>(terms, nterms, ref, j0 + j, V::W, out + j);
  if (j < len) block<1, true>(terms, nterms, ref, j0 + j, static_cast<int>(len - j), out + j);
}
