#include "neighbours/NeighbourSearch.hpp"

#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "neighbours/CutoffTree.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shizuku {

namespace {
std::array<const double*, 3> positions(const Particles& p) {
    std::array<const double*, 3> x{nullptr, nullptr, nullptr};
    for (int k = 0; k < p.dim(); ++k) x[k] = p.component(field::position, k);
    for (int k = p.dim(); k < 3; ++k) x[k] = x[0];
    return x;
}
std::size_t cellCap(std::size_t n) { return 2 * n + 64; }

// Rows [begin(t), begin(t+1)) of thread t of nt: contiguous blocks, so that concatenating the
// blocks in thread order gives the same list for any thread count.
std::size_t blockBegin(std::size_t n, int t, int nt) { return n * static_cast<std::size_t>(t) / nt; }

// Fills `list` with rows [0, n): makeRow() gives each thread a function row(i, js) that appends
// the neighbours of i to js. Each thread encodes a contiguous block of rows into its own buffer;
// the buffers are concatenated in block order.
template <class MakeRow> void buildRows(NeighbourList& list, std::size_t n, MakeRow&& makeRow) {
    // The last list's size is a good guess of this one's (the particles moved little); its memory
    // is released first, so that the old and new lists never coexist.
    const std::size_t guess = list.words.size();
    std::vector<std::uint16_t>().swap(list.words);
    list.offset.assign(n + 1, 0);
    list.farCount.assign(n, 0);
    const int maxThreads = omp_get_max_threads();
    std::vector<std::vector<std::uint16_t>> buffer(maxThreads);
    std::vector<std::uint64_t> base(maxThreads + 1, 0);
    std::uint64_t entries = 0;
#pragma omp parallel reduction(+ : entries)
    {
        const int t = omp_get_thread_num(), nt = omp_get_num_threads();
        std::vector<std::uint16_t>& out = buffer[t];
        const std::size_t begin = blockBegin(n, t, nt), end = blockBegin(n, t + 1, nt);
        out.reserve(guess ? 21 * guess / (20 * nt) : 48 * (end - begin));
        auto row = makeRow();
        std::vector<std::uint32_t> js;
        for (std::size_t i = begin; i < end; ++i) {
            js.clear();
            row(i, js);
            const std::size_t before = out.size();
            list.farCount[i] = appendRow(out, i, js.data(), js.size());
            list.offset[i + 1] = out.size() - before;
            entries += js.size();
        }
#pragma omp barrier
#pragma omp single
        {
            for (int b = 0; b < nt; ++b) base[b + 1] = base[b] + buffer[b].size();
            list.words.resize(base[nt]);
        }
        std::uint64_t running = base[t];
        for (std::size_t i = begin; i < end; ++i) {
            running += list.offset[i + 1];
            list.offset[i + 1] = running;
        }
        std::copy(out.begin(), out.end(), list.words.begin() + base[t]);
        std::vector<std::uint16_t>().swap(out);
    }
    list.entries = entries;
}
} // namespace

void NeighbourSearch::prepare(Particles& p, const Domain& domain, double radius) {
    prepare(p, domain, std::vector<double>(p.size(), radius));
}

void NeighbourSearch::prepare(Particles& p, const Domain& domain, const std::vector<double>& cutoff) {
    if (cutoff.size() != p.size()) throw std::logic_error("NeighbourSearch::prepare: one cutoff per real particle");
    // A blown-up particle (NaN or infinite h) must not stretch the grid: it gets the largest
    // finite cutoff, and the watchdog reports it.
    double radius = 0;
    for (double c : cutoff) {
        if (std::isfinite(c)) radius = std::max(radius, c);
    }
    if (dist_) radius = dist_->maxAcrossRanks(radius);
    if (!(radius > 0) && p.size() > 0) throw std::logic_error("NeighbourSearch::prepare: no positive finite cutoff");
    radius_ = radius;
    prepared_ = false;
    p.clearGhosts();
    domain.wrap(p);
    std::vector<double> migrated; // a distributed run's cutoffs, moved with their particles
    if (dist_) {
        migrated = cutoff;
        sortByCell(p, false); // the serial run's grid over every process's particles
        dist_->migrate(p, migrated, grid_, candidates_);
    }
    const std::vector<double>& cut = dist_ ? migrated : cutoff;
    for (int k = 0; k < domain.dim; ++k) {
        if (domain.periodic[k] && domain.length(k) < 2 * radius) {
            throw RunError(fmt::format(
                "periodic direction {} is {:g} long but the kernel support needs {:g}: the box must "
                "be at least two kernel supports wide (use more particles or a smaller eta)",
                k, domain.length(k), 2 * radius));
        }
    }
    sortByCell(p, true);
    const std::size_t n = p.size();
    cutoff_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double c = cut[order_[k]];
        cutoff_[k] = std::isfinite(c) && c > 0 ? c : radius;
    }
    addPeriodicImages(p, domain);
    cutoff_.resize(p.total());
    cutoff_.shrink_to_fit(); // grown from n: no spare capacity kept between builds
    for (std::size_t g = n; g < p.total(); ++g) cutoff_[g] = cutoff_[p.ghostOwner(g)];
    if (dist_) {
        const CellGrid::Bounds box = dist_->uniteBounds(CellGrid::bounds(p.dim(), positions(p), p.total()), p.dim());
        const std::size_t cap = cellCap(dist_->sumAcrossRanks(p.total()));
        grid_.build(p.dim(), positions(p), p.total(), radius, cap, box, nullptr);
        std::vector<std::uint32_t> order;
        dist_->addRemote(p, cutoff_, grid_, order);
        grid_.build(p.dim(), positions(p), p.total(), radius, cap, box, order.data());
    } else {
        grid_.build(p.dim(), positions(p), p.total(), radius, cellCap(p.total()));
    }
    keepBuildPositions(p);
    real_ = n;
    ghosts_ = p.ghostCount();
    slack_ = 0;
    refreshes_ = 0;
    buildCandidates(p);
    prepared_ = true;
}

void NeighbourSearch::keepBuildPositions(const Particles& p) {
    // Kept as doubles, so a displacement is exact: no rounding bound enters the reuse test, which
    // therefore does not depend on the box's size (float offsets from one point of the box cost
    // 2^-23 of its size, more than the skin with 10^6 particles in 1D, and the list was rebuilt at
    // every step) nor on how the particles are grouped (a distributed run decides as the serial
    // run does, bit for bit).
    const std::size_t n = p.size();
    for (int k = 0; k < 3; ++k) {
        x0_[k].clear();
        if (k >= p.dim() || n == 0) continue;
        const double* x = p.component(field::position, k);
        x0_[k].assign(x, x + n);
    }
}

void NeighbourSearch::sortByCell(Particles& p, bool reorder) {
    const std::size_t n = p.size();
    if (dist_) {
        const CellGrid::Bounds box = dist_->uniteBounds(CellGrid::bounds(p.dim(), positions(p), n), p.dim());
        grid_.build(p.dim(), positions(p), n, radius_, cellCap(dist_->sumAcrossRanks(n)), box, nullptr);
    } else {
        grid_.build(p.dim(), positions(p), n, radius_, cellCap(n));
    }
    if (!reorder) return;
    order_ = grid_.items();
    bool sorted = true;
    for (std::size_t k = 0; k < n && sorted; ++k) sorted = order_[k] == k;
    if (!sorted) p.permute(std::vector<std::size_t>(order_.begin(), order_.end()));
}

void NeighbourSearch::addPeriodicImages(Particles& p, const Domain& domain) {
    // One direction at a time, including images made for earlier directions: corner and edge
    // images then come out right without a special case.
    for (int k = 0; k < domain.dim; ++k) {
        if (!domain.periodic[k]) continue;
        const double lo = domain.min[k], hi = domain.max[k], L = domain.length(k);
        const std::size_t count = p.total();
        std::vector<std::pair<std::size_t, double>> images;
        const double* x = p.component(field::position, k);
        for (std::size_t i = 0; i < count; ++i) {
            if (x[i] < lo + radius_) images.push_back({i, +L});
            if (x[i] >= hi - radius_) images.push_back({i, -L});
        }
        p.reserve(p.total() + images.size()); // every field grows once, to its exact size
        for (auto [i, shift] : images) {
            std::array<double, 3> s{0, 0, 0};
            s[k] = shift;
            p.addGhost(i, s);
        }
    }
}

void NeighbourSearch::buildCandidates(const Particles& p) {
    const std::size_t n = p.size(), total = p.total();
    const int dim = p.dim();
    const auto x = positions(p);
    const auto& items = grid_.items();
    // Coordinates and cutoffs copied into the grid's cell order: a run of adjacent cells is then
    // scanned through contiguous memory (no indirection in the distance test).
    std::array<std::vector<double>, 3> xs;
    std::vector<double> cs(total);
    for (int k = 0; k < dim; ++k) xs[k].resize(total);
#pragma omp parallel for schedule(static)
    for (std::size_t s = 0; s < total; ++s) {
        const std::uint32_t j = items[s];
        for (int k = 0; k < dim; ++k) xs[k][s] = x[k][j];
        cs[s] = cutoff_[j];
    }
    const double* xs0 = xs[0].data();
    const double* xs1 = dim > 1 ? xs[1].data() : xs0;
    const double* xs2 = dim > 2 ? xs[2].data() : xs0;
    const double w1 = dim > 1 ? 1.0 : 0.0, w2 = dim > 2 ? 1.0 : 0.0;
    // The pair criterion, one expression for both searches: they find the same pairs.
    auto isPair = [&](const double* xi, double ci, std::size_t s) {
        const double d0 = xi[0] - xs0[s], d1 = w1 * (xi[1] - xs1[s]), d2 = w2 * (xi[2] - xs2[s]);
        const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
        const double c = std::max(ci, cs[s]);
        return r2 < c * c;
    };
    lastSearchUsedTree_ = useTree(p);
    if (!lastSearchUsedTree_) {
        buildRows(candidates_, n, [&] {
            return [&](std::size_t i, std::vector<std::uint32_t>& out) {
                const double xi[3] = {x[0][i], dim > 1 ? x[1][i] : 0.0, dim > 2 ? x[2][i] : 0.0};
                const double ci = cutoff_[i];
                grid_.forEachRun(xi, [&](std::size_t b, std::size_t e) {
                    for (std::size_t s = b; s < e; ++s) {
                        if (isPair(xi, ci, s) && items[s] != i) out.push_back(items[s]);
                    }
                });
            };
        });
        return;
    }
    // The tree over the grid's slots; each row's slots sorted, so that the row is the one the
    // grid's scan (cells in linear order, slots in order within them) would give.
    CutoffTree tree;
    tree.build(dim, {xs0, xs1, xs2}, cs.data(), total);
    buildRows(candidates_, n, [&] {
        return [&, slots = std::vector<std::uint32_t>()](std::size_t i, std::vector<std::uint32_t>& out) mutable {
            const double xi[3] = {x[0][i], dim > 1 ? x[1][i] : 0.0, dim > 2 ? x[2][i] : 0.0};
            const double ci = cutoff_[i];
            slots.clear();
            tree.forEachNear(xi, ci, [&](std::uint32_t s) {
                if (isPair(xi, ci, s) && items[s] != i) slots.push_back(s);
            });
            std::sort(slots.begin(), slots.end());
            for (std::uint32_t s : slots) out.push_back(items[s]);
        };
    });
}

bool NeighbourSearch::useTree(const Particles& p) {
    // The grid tests every particle of the 3^D cells around each real particle: in a uniform 3D
    // box about 600 tests per particle for 80 candidates, and then it is twice as fast as the
    // tree; where a few cells, sized for the largest cutoff, hold a dense core, far more (over
    // 10 000 per particle in a collapsing cloud), and the tree is faster. The tree needs
    // finite positions (a blown-up particle, which the watchdog reports, keeps the grid).
    gridTests_ = 0;
    const std::size_t n = p.size();
    if (n == 0) return false;
    const int dim = p.dim();
    const auto x = positions(p);
    double tests = 0;
    bool finite = true;
#pragma omp parallel for schedule(static) reduction(+ : tests) reduction(&& : finite)
    for (std::size_t i = 0; i < n; ++i) {
        const double xi[3] = {x[0][i], dim > 1 ? x[1][i] : 0.0, dim > 2 ? x[2][i] : 0.0};
        finite = finite && std::isfinite(xi[0]) && std::isfinite(xi[1]) && std::isfinite(xi[2]);
        grid_.forEachRun(xi, [&](std::size_t b, std::size_t e) { tests += static_cast<double>(e - b); });
    }
    gridTests_ = tests / static_cast<double>(n);
    if (!finite) return false;
    if (search_ != CandidateSearch::automatic) return search_ == CandidateSearch::tree;
    return gridTests_ > treeThreshold;
}

bool NeighbourSearch::refresh(Particles& p) {
    if (!prepared_ || p.size() != real_ || p.ghostCount() != ghosts_) return false;
    const std::size_t n = p.size();
    double d2max = 0;
    const int dim = p.dim();
    const auto x = positions(p);
#pragma omp parallel for schedule(static) reduction(max : d2max)
    for (std::size_t i = 0; i < n; ++i) {
        double d2 = 0;
        for (int k = 0; k < dim; ++k) {
            const double d = x[k][i] - x0_[k][i];
            d2 += d * d;
        }
        // NaN (a blown-up particle): infinite slack, so that nothing is trusted.
        d2max = std::max(d2max, std::isnan(d2) ? HUGE_VAL : d2);
    }
    if (dist_) d2max = dist_->maxAcrossRanks(d2max);
    slack_ = 2 * std::sqrt(d2max);
    ++refreshes_;
    p.updateGhosts(p.fieldNames());
    if (dist_) dist_->refreshRemote(p);
    return true;
}

double NeighbourSearch::motionAllowance(int steps) const {
    return steps > 0 && refreshes_ > 0 ? steps * slack_ / static_cast<double>(refreshes_) : 0.0;
}

bool NeighbourSearch::covers(const Particles& p, const double* H, double scale) const {
    if (!prepared_ || p.size() != real_) return false;
    bool all = true;
#pragma omp parallel for schedule(static) reduction(&& : all)
    for (std::size_t i = 0; i < real_; ++i) all = all && scale * H[i] <= reach(i) * (1 + 1e-12);
    return all;
}

void NeighbourSearch::buildList(const Particles& p, const double* H, NeighbourList& list) const {
    const std::size_t n = p.size();
    const int dim = p.dim();
    if (!prepared_ || n != real_ || p.ghostCount() != ghosts_) {
        throw std::logic_error("buildList: the particles are not the ones of the last prepare()");
    }
    // Candidates only cover supports up to reach(i): a larger H would silently lose pairs.
    for (std::size_t i = 0; i < p.total(); ++i) {
        if (H[i] > reach(i) * (1 + 1e-12)) { // NaN passes: the watchdog reports it
            throw std::logic_error(fmt::format("buildList: support H = {:g} of particle {} exceeds the reach {:g} "
                                               "of the candidates of the last prepare()",
                                               H[i], i, reach(i)));
        }
    }
    const auto x = positions(p);
    buildRows(list, n, [&] {
        return [&, rows = RowReader(candidates_)](std::size_t i, std::vector<std::uint32_t>& out) mutable {
            for (std::uint32_t j : rows(i)) {
                double r2 = 0;
                for (int k = 0; k < dim; ++k) {
                    const double d = x[k][i] - x[k][j];
                    r2 += d * d;
                }
                const double R = std::max(H[i], H[j]);
                if (r2 < R * R) out.push_back(j);
            }
        };
    });
}

std::size_t NeighbourSearch::bytes() const {
    std::size_t b = candidates_.bytes() + grid_.bytes() + cutoff_.capacity() * sizeof(double) +
                    order_.capacity() * sizeof(std::uint32_t);
    for (const auto& x : x0_) b += x.capacity() * sizeof(double);
    return b;
}

} // namespace shizuku
