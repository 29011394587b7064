#pragma once
// A k-d tree over points that each carry a cutoff, for the candidate search where the cutoffs
// span orders of magnitude (a collapsing cloud, a planet's surface against vacuum): there the
// cell grid, whose cells must hold the largest cutoff, puts a dense core's thousands of particles
// into a few cells and tests every pair among them.
//
// forEachNear(x, c, f) calls f(s) for every point s of every leaf whose box is nearer to x than
// max(c, the leaf's largest c_s): a superset of the points with |x - x_s| < max(c, c_s), the pair
// criterion of the candidate list, which the caller tests itself (with the grid search's own
// arithmetic, so that both find the same pairs). The points are numbered as the caller gave them
// (the grid's slots); the calls come in the tree's order, so a caller that needs the grid's order
// sorts them (NeighbourSearch::buildCandidates does).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace shizuku {

class CutoffTree {
public:
    // Builds over points [0, n) of x[0..dim) with cutoffs c; keeps pointers to the arrays, which
    // must outlive the queries. Leaves hold at most `leafSize` points.
    void build(int dim, const std::array<const double*, 3>& x, const double* c, std::size_t n,
               std::size_t leafSize = 12);

    template <class F> void forEachNear(const double* xi, double ci, F&& f) const {
        if (nodes_.empty()) return;
        std::uint32_t stack[128];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& node = nodes_[stack[--top]];
            const double R = ci > node.cmax ? ci : node.cmax;
            double d2 = 0;
            for (int k = 0; k < dim_; ++k) {
                const double below = node.lo[k] - xi[k], above = xi[k] - node.hi[k];
                const double d = below > 0 ? below : (above > 0 ? above : 0.0);
                d2 += d * d;
            }
            if (d2 >= R * R) continue;
            if (node.left == 0) { // a leaf
                for (std::uint32_t q = node.begin; q < node.end; ++q) f(point_[q]);
                continue;
            }
            stack[top++] = node.left + 1;
            stack[top++] = node.left;
        }
    }

private:
    struct Node {
        double lo[3]{}, hi[3]{}; // the box of its points
        double cmax = 0;         // their largest cutoff
        std::uint32_t begin = 0, end = 0; // its points: point_[begin, end)
        std::uint32_t left = 0;  // children left and left + 1; 0: a leaf (node 0, the root, is no child)
    };
    void buildNode(std::uint32_t self, std::uint32_t begin, std::uint32_t end, std::size_t leafSize);

    int dim_ = 3;
    std::array<const double*, 3> x_{nullptr, nullptr, nullptr};
    const double* c_ = nullptr;
    std::vector<Node> nodes_;
    std::vector<std::uint32_t> point_; // the points, in the tree's order
};

} // namespace shizuku
