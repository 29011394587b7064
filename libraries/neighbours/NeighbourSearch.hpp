#pragma once
// Neighbour search with a reusable candidate (Verlet) list.
//
// prepare() wraps periodic positions, sorts particles by cell (so that neighbours are close in
// memory), adds periodic image particles, buckets everything in a cell grid and lists, for each
// real particle i, every particle j (real or ghost) with r_ij < max(c_i, c_j) at that moment,
// where c is a per-particle cutoff (the support H plus a skin).
//
// The list stays complete while particles move, as long as every support still fits inside its
// cutoff with room for the motion: a pair that now has r < max(H_i, H_j) = H_k had, when listed,
// r_b <= r + d_i + d_j < H_k + 2 d_max. So the candidates serve supports up to
// reach_i = c_i - 2 d_max (d_max: the largest displacement of a real particle since prepare()).
// refresh() measures d_max and copies every field of the owners into their ghosts (a ghost is its
// owner plus a fixed periodic shift), which is all a reused list needs. Positions are not wrapped
// while a list is reused (a particle that crossed a periodic face stays just outside it, paired
// with the right images); the next prepare() wraps them.
#include "core/Particles.hpp"
#include "neighbours/CellGrid.hpp"
#include "neighbours/Domain.hpp"
#include "neighbours/NeighbourList.hpp"
#include "neighbours/SearchDistribution.hpp"

#include <vector>

namespace shizuku {

// How prepare() finds the candidates: over the cell grid (cells as wide as the largest cutoff),
// over a k-d tree of the cutoffs (CutoffTree.hpp; never with a non-finite position: the grid
// then), or automatically (README.md, "Two searches"). Both give the same list, row for row in
// the same order, so every pass sums in the same order: the choice costs time, never a bit.
enum class CandidateSearch { automatic, grid, tree };

class NeighbourSearch {
public:
    // automatic (the default): the tree where the grid would test more than treeThreshold
    // particles per particle (a dense core in cells sized for the vacuum's large supports).
    void setCandidateSearch(CandidateSearch search) { search_ = search; }
    static constexpr double treeThreshold = 2000;
    // Whether the last prepare() searched with the tree.
    bool lastSearchUsedTree() const { return lastSearchUsedTree_; }
    // The grid's tests per real particle (the particles of the 3^D cells around each) at the last
    // prepare(), which the automatic choice compares with treeThreshold.
    double gridTestsPerParticle() const { return gridTests_; }

    // A distributed run's part of the search (SearchDistribution.hpp); null: serial. Not owned.
    void distribute(SearchDistribution* distribution) { dist_ = distribution; }
    SearchDistribution* distribution() const { return dist_; }

    // Prepares for supports up to `radius` for every particle (cutoff c_i = radius). Reorders the
    // real particles (every field moves with them) and rebuilds the ghosts. Throws RunError when
    // a periodic direction is shorter than 2·radius.
    void prepare(Particles& p, const Domain& domain, double radius);
    // The same with a cutoff per real particle (`cutoff[i]` for the current, unsorted order).
    void prepare(Particles& p, const Domain& domain, const std::vector<double>& cutoff);

    // For reuse of the list: measures the displacement since prepare() and refreshes every field
    // of the ghosts from their owners. False (and nothing changed) when the particle set is not
    // the one prepared (a different count), or nothing was prepared yet.
    bool refresh(Particles& p);

    // True when every real particle's support scale·H[i] fits its reach (see above): then
    // buildList and the passes over candidates() see every pair with r < max(H_i, H_j). (The
    // scale lets a caller pass h and the kernel's H/h without an array of supports.)
    bool covers(const Particles& p, const double* H, double scale = 1.0) const;

    // Candidates of the last prepare(): a superset of the pairs within support. Pairs beyond
    // max(H_i, H_j) are in it; every pass must give them no weight (the kernel is zero there).
    const NeighbourList& candidates() const { return candidates_; }
    // Largest support particle i (real or ghost) may have for the candidates to be complete.
    double reach(std::size_t i) const { return cutoff_[i] - slack_; }
    // 2 d_max of the last refresh() (0 right after prepare()).
    double slack() const { return slack_; }
    // The slack the list would need to last `steps` more refreshes at the mean rate of the list
    // so far (2 d_max per refresh since prepare()): the room for motion a new list should have.
    // 0 before the first refresh of a list, or for steps <= 0.
    double motionAllowance(int steps) const;

    // Exact pair list for supports H[i] (length p.total(), ghosts included): j listed for i when
    // r_ij < max(H_i, H_j), in candidate order. Requires H[i] <= reach(i) (std::logic_error
    // otherwise: pairs would be missed).
    void buildList(const Particles& p, const double* H, NeighbourList& list) const;

    const CellGrid& grid() const { return grid_; }
    // Memory held between steps: the candidates, the grid, the cutoffs and build positions.
    std::size_t bytes() const;
    // Largest cutoff of the last prepare() (the grid's cell size and the periodic image depth).
    double radius() const { return radius_; }
    // The sort order applied by the last prepare(): new index k held old index order()[k].
    const std::vector<std::uint32_t>& order() const { return order_; }

private:
    // The grid over the real particles; reorder: sorts them by its cells.
    void sortByCell(Particles& p, bool reorder);
    void addPeriodicImages(Particles& p, const Domain& domain);
    void buildCandidates(const Particles& p);
    bool useTree(const Particles& p);
    void keepBuildPositions(const Particles& p);

    CellGrid grid_;
    double radius_ = 0;
    double slack_ = 0;
    std::vector<std::uint32_t> order_;
    std::vector<double> cutoff_;             // per slot, ghosts included
    std::array<std::vector<double>, 3> x0_;  // real positions at prepare()
    std::size_t refreshes_ = 0;              // refresh() calls since prepare()
    std::size_t real_ = 0, ghosts_ = 0;      // the particle set prepared
    bool prepared_ = false;
    NeighbourList candidates_;
    CandidateSearch search_ = CandidateSearch::automatic;
    bool lastSearchUsedTree_ = false;
    double gridTests_ = 0;
    SearchDistribution* dist_ = nullptr;
};

} // namespace shizuku
