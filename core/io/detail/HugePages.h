// Large arrays that are written once from start to end (a take's positions
// as a reader decodes them) fault in a 4 KB page at a time unless the kernel
// is told it may use huge pages: on Linux with transparent huge pages in
// "madvise" mode (the common default) that costs a 96 MB C3D most of its
// reading time. Elsewhere, or for small arrays, a no-op.
#pragma once

#include <Eigen/Core>

#include <cstddef>

namespace md::io::detail {

// Advises huge pages for the whole pages inside [p, p + bytes), before they are
// first written. Only arrays of at least a few MB are worth it.
void adviseHugePages(void* p, std::size_t bytes);

// Resizes an Eigen array that is about to be written whole (fresh memory of a
// new size), huge pages advised before its first write.
template <class Dense>
void resizeForWrite(Dense& a, Eigen::Index rows, Eigen::Index cols) {
  a.resize(rows, cols);
  adviseHugePages(a.data(), static_cast<std::size_t>(a.size()) * sizeof(typename Dense::Scalar));
}

}  // namespace md::io::detail
