#include "neighbours/CutoffTree.hpp"

#include <algorithm>
#include <numeric>

namespace shizuku {

void CutoffTree::build(int dim, const std::array<const double*, 3>& x, const double* c, std::size_t n,
                       std::size_t leafSize) {
    dim_ = dim;
    x_ = x;
    c_ = c;
    nodes_.clear();
    point_.resize(n);
    std::iota(point_.begin(), point_.end(), 0u);
    if (n == 0) return;
    nodes_.reserve(4 * n / std::max<std::size_t>(leafSize, 1) + 2); // median splits: about 2 n / leafSize
    nodes_.emplace_back();
    buildNode(0, 0, static_cast<std::uint32_t>(n), leafSize);
}

// Fills node `self` with points [begin, end) and builds its subtree: the two children of a node
// are appended together, so that they sit at `left` and `left + 1`.
void CutoffTree::buildNode(std::uint32_t self, std::uint32_t begin, std::uint32_t end, std::size_t leafSize) {
    Node node{};
    node.begin = begin;
    node.end = end;
    for (int k = 0; k < dim_; ++k) {
        double lo = x_[k][point_[begin]], hi = lo;
        for (std::uint32_t q = begin; q < end; ++q) {
            lo = std::min(lo, x_[k][point_[q]]);
            hi = std::max(hi, x_[k][point_[q]]);
        }
        node.lo[k] = lo;
        node.hi[k] = hi;
    }
    for (std::uint32_t q = begin; q < end; ++q) node.cmax = std::max(node.cmax, c_[point_[q]]);
    nodes_[self] = node;
    if (end - begin <= leafSize) return;
    int axis = 0;
    for (int k = 1; k < dim_; ++k) {
        if (node.hi[k] - node.lo[k] > node.hi[axis] - node.lo[axis]) axis = k;
    }
    const std::uint32_t mid = begin + (end - begin) / 2;
    const double* xa = x_[axis];
    std::nth_element(point_.begin() + begin, point_.begin() + mid, point_.begin() + end,
                     [xa](std::uint32_t a, std::uint32_t b) { return xa[a] < xa[b]; });
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_[self].left = left;
    nodes_.emplace_back();
    nodes_.emplace_back();
    buildNode(left, begin, mid, leafSize);
    buildNode(left + 1, mid, end, leafSize);
}

} // namespace shizuku
