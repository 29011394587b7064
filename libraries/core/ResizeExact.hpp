#pragma once
// Resizing of the arrays that are counted as memory held between steps (scratch, the neighbour
// list, the search's cutoffs). std::vector::resize grows the capacity geometrically (libstdc++
// at least doubles it), so one more ghost or one more pair at a list rebuild would double such an
// array's footprint for the rest of the run; reserve(n) allocates exactly n.
#include <cstddef>
#include <vector>

namespace shizuku {

template <class T, class Alloc> void resizeExact(std::vector<T, Alloc>& v, std::size_t n) {
    if (n > v.capacity()) v.reserve(n);
    v.resize(n);
}

} // namespace shizuku
