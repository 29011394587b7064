#include "integrators/BlockTimeSteps.hpp"

#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "integrators/LeapfrogFields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <queue>
#include <utility>

namespace shizuku {

namespace {

const char* const beginField = "TimeStepBegin"; // tick at which the particle's step started
const char* const endField = "TimeStepEnd";     // tick at which it ends
const char* const limitField = "TimeStepLimit"; // the step it allows, limited, at the last synchronisation

constexpr std::int64_t cycleTicks = std::int64_t{1} << BlockTimeSteps::depth;
constexpr double unlimited = DBL_MAX; // "no criterion binds", stored finite (the watchdog checks every field)

std::int64_t stepTicks(int k) { return std::int64_t{1} << (BlockTimeSteps::depth - k); }

// Calls f(j) for each particle j within support of real particle i, r_ij < max(H_i, H_j): a real
// index (periodic images map to their owners) or, in a distributed run, a remote ghost's slot,
// whose per-slot entry the limiter exchanges with the owner (Evaluator::foldIntoOwners).
// `rows` reads the step's (compact) pair list.
template <class F>
void forNeighbours(const Particles& p, RowReader& rows, const std::vector<double>& H, std::size_t i, F&& f) {
    const int D = p.dim();
    const double* x[3] = {nullptr, nullptr, nullptr};
    for (int k = 0; k < D; ++k) x[k] = p.component(field::position, k);
    for (const std::size_t j : rows(i)) {
        double r2 = 0;
        for (int k = 0; k < D; ++k) {
            const double d = x[k][i] - x[k][j];
            r2 += d * d;
        }
        const double R = std::max(H[i], H[j]);
        if (r2 < R * R) f(standInSlot(p, j));
    }
}

void supports(const Particles& p, double supportRatio, std::vector<double>& H) {
    const double* h = p.scalar(field::smoothingLength);
    H.resize(p.total());
    for (std::size_t i = 0; i < p.total(); ++i) H[i] = supportRatio * h[i];
}

bool pairsCover(const Particles& p, const NeighbourList& pairs) { return pairs.particles() == p.size(); }

} // namespace

ParamList BlockTimeStepSettings::params() {
    return {
        ParamSpec::integer("maxLevels", 10,
                           "bins below the top step: at each synchronisation of all particles the top step is at most "
                           "2^maxLevels times the smallest step any particle allows (0: global steps)")
            .atLeast(0)
            .atMost(30),
        ParamSpec::flag("limiter", true,
                        "Saitoh & Makino (2009): a step is at most neighbourRatio times the neighbours' steps, and "
                        "active particles wake neighbours whose step is longer than that"),
        ParamSpec::integer("neighbourRatio", 4, "largest ratio of two neighbours' steps under the limiter (a power of two)")
            .atLeast(2)
            .atMost(1024),
    };
}

BlockTimeStepSettings BlockTimeStepSettings::fromParams(const Params& p) {
    BlockTimeStepSettings s;
    s.maxLevels = static_cast<int>(p.integer("maxLevels"));
    s.limiter = p.flag("limiter");
    s.neighbourRatio = static_cast<int>(p.integer("neighbourRatio"));
    if (!std::has_single_bit(static_cast<unsigned>(s.neighbourRatio))) {
        throw p.error("neighbourRatio", fmt::format("{} is not a power of two: steps come in powers of two, so the "
                                                    "ratio must be 2, 4, 8, ...",
                                                    s.neighbourRatio));
    }
    if (!s.limiter && p.given("neighbourRatio")) {
        throw p.error("neighbourRatio", "neighbourRatio applies to the limiter only, which is off (limiter: false)");
    }
    return s;
}

BlockTimeSteps::BlockTimeSteps(const BlockTimeStepSettings& s) : settings_(s), updatesPerBin_(depth + 1, 0) {}

std::string BlockTimeSteps::describe() const {
    return fmt::format("individual time steps (up to {} levels below the top step{})", settings_.maxLevels,
                       settings_.limiter
                           ? fmt::format(", Saitoh-Makino limiter with neighbour ratio {}", settings_.neighbourRatio)
                           : std::string(", no limiter"));
}

void BlockTimeSteps::declareFields(Particles& p, leapfrog::KickFields kicks) {
    kicks_ = std::move(kicks);
    p.addScalar(field::timeBin, true);
    p.addScalar(beginField);
    p.addScalar(endField);
    p.addScalar(field::timeStepActive);
    p.addScalar(limitField);
}

int BlockTimeSteps::ratioLevels() const { return std::countr_zero(static_cast<unsigned>(settings_.neighbourRatio)); }

double BlockTimeSteps::binStep(int k) const { return std::ldexp(top_, -k); }

void BlockTimeSteps::setTop(double top) {
    top_ = top;
    tick_ = std::ldexp(top, -depth); // exact: a power-of-two scaling
    for (int k = 0; k <= depth; ++k) binSteps_[k] = std::ldexp(top, -k);
}

void BlockTimeSteps::synchronised(Evaluator& evaluator, const TimeStepSettings& settings) {
    Particles& p = evaluator.particles();
    const std::size_t n = p.size();
    double* limit = p.scalar(limitField);
    const TimestepCriteria criteria(p, settings, evaluator.evolved(), evaluator.energyLimitedMaterials());
    const double effect = evaluator.effectLimit();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) limit[i] = std::min(criteria(i), effect);
    if (settings_.limiter && pairsCover(p, evaluator.pairs())) {
        // (a) over every pair: L_j <= R L_i. The least solution, L_i = min_j L_j R^(hops i..j), is
        // a shortest-path problem with multiplicative weights R > 1 (exact: R is a power of two),
        // so it does not depend on the order of the relaxations: Dijkstra within a process, and in
        // a distributed run rounds in which the lowered limits of remote ghosts go back to their
        // owners, which relax from there, until no limit changes anywhere.
        const double R = settings_.neighbourRatio;
        std::vector<double> H;
        supports(p, evaluator.supportRatio(), H);
        std::vector<double> L(limit, limit + n);
        L.resize(p.total(), unlimited);
        evaluator.toRemoteGhosts(L);
        using Item = std::pair<double, std::uint32_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
        for (std::size_t i = 0; i < n; ++i) {
            if (L[i] < unlimited) queue.push({L[i], static_cast<std::uint32_t>(i)});
        }
        RowReader rows(evaluator.pairs());
        for (;;) {
            while (!queue.empty()) {
                const auto [value, i] = queue.top();
                queue.pop();
                if (value != L[i]) continue; // lowered since: a later entry has it
                const double bound = R * value;
                forNeighbours(p, rows, H, i, [&](std::size_t j) {
                    if (L[j] > bound) {
                        L[j] = bound;
                        if (j < n) queue.push({bound, static_cast<std::uint32_t>(j)});
                    }
                });
            }
            const std::vector<std::uint32_t> lowered = evaluator.foldIntoOwners(L, false);
            if (!evaluator.anyAcrossRanks(!lowered.empty())) break;
            for (const std::uint32_t i : lowered) queue.push({L[i], i});
        }
        std::copy(L.begin(), L.begin() + static_cast<std::ptrdiff_t>(n), limit);
    }
    for (std::size_t i = 0; i < n; ++i) limit[i] = std::min(limit[i], unlimited);
    inCycle_ = false;
}

void BlockTimeSteps::startCycle(Evaluator& evaluator, double time, double until) {
    Particles& p = evaluator.particles();
    const std::size_t n = p.size();
    const double* L = p.scalar(limitField);
    double smallest = unlimited, largest = 0;
    for (std::size_t i = 0; i < n; ++i) {
        smallest = std::min(smallest, L[i]);
        largest = std::max(largest, L[i]);
    }
    smallest = evaluator.minAcrossRanks(smallest); // a cycle is every process's
    largest = evaluator.maxAcrossRanks(largest);
    double top = smallest < unlimited ? smallest : std::numeric_limits<double>::infinity();
    evaluator.checkStep(top); // the global step would be this one
    int m = 0;
    while (m < settings_.maxLevels && std::ldexp(top, m + 1) <= largest) ++m;
    top = std::ldexp(top, m);
    // Land exactly on `until` instead of overshooting it by a sliver (as a global step does).
    if (time + top >= until || time + 1.5 * top > until) top = std::min(top, until - time);
    setTop(top);
    double* bin = p.scalar(field::timeBin);
    double* begin = p.scalar(beginField);
    double* end = p.scalar(endField);
    for (std::size_t i = 0; i < n; ++i) {
        int k = 0;
        while (k < depth && binSteps_[k] > L[i]) ++k;
        if (binSteps_[k] > L[i]) {
            throw RunError(fmt::format("individual time steps: particle id {} allows a step of {:g}, below the finest "
                                       "bin ({:g} / 2^{}) of a cycle whose top step is {:g}",
                                       p.ids()[i], L[i], top, depth, top));
        }
        bin[i] = k;
        begin[i] = 0;
        end[i] = static_cast<double>(stepTicks(k));
    }
    t0_ = time;
    now_ = 0;
    inCycle_ = true;
    ++cycles_;
}

double BlockTimeSteps::advance(Evaluator& evaluator, Clock& clock, double until, const TimeStepSettings& criteria) {
    using namespace leapfrog;
    Particles& p = evaluator.particles();
    if (!inCycle_) startCycle(evaluator, clock.time, until);
    std::size_t n = p.size();
    double* begin = p.scalar(beginField);
    double* end = p.scalar(endField);
    double* active = p.scalar(field::timeStepActive);
    const double* bin = p.scalar(field::timeBin);
    const double now = static_cast<double>(now_);
    // Opening half kicks of the particles whose step starts now: v_{1/2} = v + Δt_i/2 a.
    for (const Kick& k : kicks(p, kicks_, true)) {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            if (begin[i] != now) continue;
            const double dt = stepLength(begin[i], end[i]);
            k.target[i] = k.source[i] + 0.5 * dt * k.rate[i];
        }
    }
    // The sub-step: to the next tick at which a step ends.
    double nextEnd = static_cast<double>(cycleTicks);
    for (std::size_t i = 0; i < n; ++i) nextEnd = std::min(nextEnd, end[i]);
    nextEnd = evaluator.minAcrossRanks(nextEnd); // the sub-step is every process's
    const double dtSub = stepLength(now, nextEnd);
    const double tEnd = t0_ + tick_ * nextEnd;
    evaluator.checkStep(dtSub);
    // Counted here, summed over the processes with the other counters at the end (summary()).
    std::vector<double> counts(summaryCounts, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        active[i] = end[i] == nextEnd ? 1.0 : 0.0;
        if (end[i] == nextEnd) {
            counts[activeCount] += 1;
            counts[updatesFirst + static_cast<std::size_t>(bin[i])] += 1;
        }
    }
    // Every particle of every process active: a global step's evaluation.
    const bool all = evaluator.minAcrossRanks(counts[activeCount] == static_cast<double>(n) ? 1.0 : 0.0) == 1.0;
    // Drift everyone (driftSlots): the real particles, and in a distributed run the remote ghosts
    // on the processes that hold them, so that the halo sends only what something else wrote.
    const EvaluationSet set = all ? EvaluationSet::all : EvaluationSet::active;
    evaluator.drift([&](std::size_t first, std::size_t last, bool positions) { driftSlots(p, first, last, nextEnd, positions); },
                    driftedFields(evaluator.evolved()), set);
    evaluator.evaluate(tEnd, set);
    // Rates may have re-sorted the particles: fetch every pointer again. Closing half kicks.
    n = p.size();
    begin = p.scalar(beginField);
    end = p.scalar(endField);
    active = p.scalar(field::timeStepActive);
    for (const Kick& k : kicks(p, kicks_, false)) {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            if (active[i] == 0) continue;
            const double dt = stepLength(begin[i], end[i]);
            k.target[i] = k.source[i] + 0.5 * dt * k.rate[i];
        }
    }
    now_ = static_cast<std::int64_t>(nextEnd);
    clock.time = tEnd;
    ++subSteps_;
    if (now_ == cycleTicks) {
        // Everyone is synchronised: the steps for the next cycle, whose top step is set when it
        // starts (it depends on the next output time).
        synchronised(evaluator, criteria);
        touched_.clear();
        for (std::size_t i = 0; i < n; ++i) {
            if (active[i] != 0) touched_.push_back(static_cast<std::uint32_t>(i));
        }
    } else {
        counts[wakeCount] = static_cast<double>(reassign(evaluator, criteria));
    }
    summary(evaluator, counts);
    return dtSub;
}

void BlockTimeSteps::driftSlots(Particles& p, std::size_t first, std::size_t last, double nextEnd, bool positions) const {
    using namespace leapfrog;
    const double now = static_cast<double>(now_);
    const double dtSub = stepLength(now, nextEnd);
    const double* begin = p.scalar(beginField);
    const double* end = p.scalar(endField);
    const double* active = p.scalar(field::timeStepActive);
    for (int k = 0; positions && k < p.dim(); ++k) {
        double* x = p.component(field::position, k);
        const double* vh = p.component(halfVelocity, k);
#pragma omp parallel for schedule(static)
        for (std::size_t i = first; i < last; ++i) x[i] += dtSub * vh[i];
    }
    for (const Kick& k : kicks(p, kicks_, false)) {
#pragma omp parallel for schedule(static)
        for (std::size_t i = first; i < last; ++i) {
            const double dt = stepLength(begin[i], end[i]);
            if (active[i] != 0) {
                k.target[i] = k.source[i] + 0.5 * dt * k.rate[i];
            } else {
                k.target[i] = k.source[i] + (stepLength(begin[i], nextEnd) - 0.5 * dt) * k.rate[i];
            }
        }
    }
}

std::vector<std::string> BlockTimeSteps::driftedFields(const std::vector<EvolvedField>& evolved) {
    std::vector<std::string> names{field::position, field::velocity};
    for (const EvolvedField& e : leapfrog::scalars(evolved)) names.push_back(e.value);
    return names;
}

void BlockTimeSteps::summary(Evaluator& evaluator, std::vector<double>& counts) {
    const Particles& p = evaluator.particles();
    const double* bin = p.scalar(field::timeBin);
    for (std::size_t i = 0; i < p.size(); ++i) counts[histogramFirst + static_cast<std::size_t>(bin[i])] += 1;
    counts[particleCount] = static_cast<double>(p.size());
    evaluator.sumAcrossRanks(counts);
    updates_ += static_cast<std::uint64_t>(counts[activeCount]);
    wakes_ += static_cast<std::uint64_t>(counts[wakeCount]);
    for (int k = 0; k <= depth; ++k) updatesPerBin_[k] += static_cast<std::uint64_t>(counts[updatesFirst + k]);
    histogram_.assign(depth + 1, 0);
    for (int k = 0; k <= depth; ++k) histogram_[k] = static_cast<std::size_t>(counts[histogramFirst + k]);
    particles_ = static_cast<std::size_t>(counts[particleCount]);
    deepest_ = static_cast<int>(evaluator.maxAcrossRanks(deepest_));
}

std::uint64_t BlockTimeSteps::reassign(Evaluator& evaluator, const TimeStepSettings& settings) {
    Particles& p = evaluator.particles();
    const std::size_t n = p.size();
    std::uint64_t wakes = 0;
    double* binField = p.scalar(field::timeBin);
    double* begin = p.scalar(beginField);
    double* end = p.scalar(endField);
    const double* active = p.scalar(field::timeStepActive);
    const TimestepCriteria criteria(p, settings, evaluator.evolved(), evaluator.energyLimitedMaterials());
    const double effect = evaluator.effectLimit();
    // The coarsest bin whose steps may start at this tick.
    const int coarsest = depth - std::countr_zero(static_cast<std::uint64_t>(now_));
    std::vector<double>& k = bins_; // per slot: remote ghosts hold their owners' bins
    k.assign(p.total(), 0.0);
    for (std::size_t i = 0; i < n; ++i) k[i] = binField[i];
    touched_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        if (active[i] == 0) continue;
        const double allowed = std::min(criteria(i), effect);
        int b = coarsest;
        while (b < depth && binSteps_[b] > allowed) ++b;
        if (binSteps_[b] > allowed) {
            throw RunError(fmt::format("individual time steps: particle id {} allows a step of {:g}, below the finest "
                                       "bin ({:g} / 2^{}) of this cycle",
                                       p.ids()[i], allowed, top_, depth));
        }
        k[i] = b;
        touched_.push_back(static_cast<std::uint32_t>(i));
    }
    std::vector<char>& woken = woken_;
    woken.assign(n, 0);
    if (settings_.limiter && pairsCover(p, evaluator.pairs())) {
        // (a) and (b) as one least fixed point: k_j >= k_i - log2 R for every pair with a
        // particle that takes a step now or was woken. Raising k only shortens steps, so any
        // order of the work list gives the same result; in a distributed run too, where the
        // remote ghosts start from their owners' bins (the active ones' new bins included), a
        // raise of a remote ghost goes back to its owner, which works on from there, in rounds
        // until no bin rises anywhere (a remote ghost's bin is never above its owner's final one).
        const double LR = ratioLevels();
        std::vector<double>& H = supports_;
        supports(p, evaluator.supportRatio(), H);
        evaluator.toRemoteGhosts(k);
        std::vector<std::uint32_t>& work = work_;
        work.assign(touched_.begin(), touched_.end());
        const auto raise = [&](std::size_t j) { // a real particle's bin rose: it works on, woken if inactive
            if (active[j] == 0 && !woken[j]) {
                woken[j] = 1;
                touched_.push_back(static_cast<std::uint32_t>(j));
            }
            work.push_back(static_cast<std::uint32_t>(j));
        };
        RowReader rows(evaluator.pairs());
        for (std::size_t head = 0;;) {
            for (; head < work.size(); ++head) {
                const std::size_t x = work[head];
                bool raised = false;
                forNeighbours(p, rows, H, x, [&](std::size_t j) {
                    if (k[j] < k[x] - LR) {
                        k[j] = k[x] - LR;
                        if (j < n) raise(j); // a remote ghost's rise goes to its owner below
                    } else if (k[x] < k[j] - LR) {
                        k[x] = k[j] - LR;
                        raised = true;
                    }
                });
                if (raised) work.push_back(static_cast<std::uint32_t>(x));
            }
            const std::vector<std::uint32_t> risen = evaluator.foldIntoOwners(k, true);
            if (!evaluator.anyAcrossRanks(!risen.empty())) break;
            for (const std::uint32_t j : risen) raise(j);
        }
    }
    const double now = static_cast<double>(now_);
    for (std::size_t i = 0; i < n; ++i) {
        if (active[i] == 0) continue;
        binField[i] = k[i];
        begin[i] = now;
        end[i] = now + static_cast<double>(stepTicks(static_cast<int>(k[i])));
        deepest_ = std::max(deepest_, static_cast<int>(k[i]));
    }
    double nextEnd = static_cast<double>(cycleTicks);
    for (std::size_t i = 0; i < n; ++i) nextEnd = std::min(nextEnd, end[i]);
    nextEnd = evaluator.minAcrossRanks(nextEnd); // the next sub-step boundary, every process's
    const std::vector<leapfrog::Kick> halves = leapfrog::kicks(p, kicks_, true); // target: the half-step values
    // Woken particles end their step at the next sub-step boundary; their opening half kick was
    // for the longer step: take back the difference, (Δt_old - Δt_new)/2 times the rates.
    // Their predicted v and u are unchanged by this (v_{1/2} + (t - t_mid) a is v_0 + (t - t_0) a).
    for (std::size_t j = 0; j < n; ++j) {
        if (!woken[j]) continue;
        binField[j] = k[j];
        deepest_ = std::max(deepest_, static_cast<int>(k[j]));
        if (end[j] <= nextEnd) continue;
        const double dtOld = stepLength(begin[j], end[j]);
        end[j] = nextEnd;
        const double dtNew = stepLength(begin[j], end[j]);
        const double back = 0.5 * (dtOld - dtNew);
        for (const leapfrog::Kick& kick : halves) kick.target[j] -= back * kick.rate[j];
        ++wakes;
    }
    return wakes;
}

std::vector<double> BlockTimeSteps::state() const {
    std::vector<double> s = {1.0, inCycle_ ? 1.0 : 0.0, t0_, top_, static_cast<double>(now_),
                             static_cast<double>(subSteps_), static_cast<double>(updates_),
                             static_cast<double>(cycles_), static_cast<double>(wakes_), static_cast<double>(deepest_)};
    for (auto u : updatesPerBin_) s.push_back(static_cast<double>(u));
    return s;
}

void BlockTimeSteps::restore(const std::vector<double>& s) {
    if (s.size() != 10 + updatesPerBin_.size() || s[0] != 1.0) {
        throw std::runtime_error(fmt::format("the stored state of the individual time steps has {} values, not the {} "
                                             "this build writes (was the integrator changed?)",
                                             s.size(), 10 + updatesPerBin_.size()));
    }
    inCycle_ = s[1] != 0;
    t0_ = s[2];
    setTop(s[3]);
    now_ = static_cast<std::int64_t>(s[4]);
    subSteps_ = static_cast<std::uint64_t>(s[5]);
    updates_ = static_cast<std::uint64_t>(s[6]);
    cycles_ = static_cast<std::uint64_t>(s[7]);
    wakes_ = static_cast<std::uint64_t>(s[8]);
    deepest_ = static_cast<int>(s[9]);
    for (std::size_t k = 0; k < updatesPerBin_.size(); ++k) updatesPerBin_[k] = static_cast<std::uint64_t>(s[10 + k]);
}

std::vector<std::size_t> BlockTimeSteps::histogram(const Particles& p) const {
    std::vector<std::size_t> h(depth + 1, 0);
    const double* bin = p.scalar(field::timeBin);
    for (std::size_t i = 0; i < p.size(); ++i) h[static_cast<std::size_t>(bin[i])] += 1;
    return h;
}

namespace {
std::string binList(const std::vector<std::uint64_t>& counts) {
    std::string s;
    for (std::size_t k = 0; k < counts.size(); ++k) {
        if (counts[k] == 0) continue;
        s += fmt::format("{}{}: {}", s.empty() ? "" : ", ", k, counts[k]);
    }
    return s.empty() ? "none" : s;
}
} // namespace

std::vector<std::size_t> BlockTimeSteps::histogramEverywhere(const Particles& p) const {
    return histogram_.empty() ? histogram(p) : histogram_;
}

std::size_t BlockTimeSteps::particlesEverywhere(const Particles& p) const {
    return histogram_.empty() ? p.size() : particles_;
}

std::string BlockTimeSteps::progress(const Particles& p) const {
    const auto h = histogramEverywhere(p);
    int lo = depth, hi = 0;
    for (int k = 0; k <= depth; ++k) {
        if (h[k] == 0) continue;
        lo = std::min(lo, k);
        hi = std::max(hi, k);
    }
    const double mean = subSteps_ ? static_cast<double>(updates_) / subSteps_ : 0.0;
    return fmt::format("bins {}-{}, {:.0f} of {} active per sub-step", lo, hi, mean, particlesEverywhere(p));
}

std::string BlockTimeSteps::statistics(const Particles& p) const {
    const double n = static_cast<double>(std::max<std::size_t>(particlesEverywhere(p), 1));
    const double mean = subSteps_ ? static_cast<double>(updates_) / subSteps_ : 0.0;
    std::string s = fmt::format(
        "Individual time steps: {} sub-steps in {} cycles, {} particle-updates ({:.3g} per particle; mean {:.1f} % of "
        "the particles active per sub-step), {} wakes, deepest bin {} ({})\n",
        subSteps_, cycles_, updates_, static_cast<double>(updates_) / n, 100.0 * mean / n, wakes_, deepest_, describe());
    s += "      particle-updates per bin: " + binList(updatesPerBin_) + "\n";
    const auto h = histogramEverywhere(p);
    s += "      particles per bin now: " + binList(std::vector<std::uint64_t>(h.begin(), h.end()));
    return s;
}

LimiterCheck BlockTimeSteps::checkLimiter(const Particles& p, const NeighbourList& pairs, double supportRatio) const {
    LimiterCheck c;
    if (!pairsCover(p, pairs)) return c;
    const std::size_t n = p.size();
    const double* bin = p.scalar(field::timeBin);
    std::vector<char> seen(p.total(), 0);
    for (auto i : touched_) {
        if (i < n) seen[i] = 1;
    }
    std::vector<double> H;
    supports(p, supportRatio, H);
    const int LR = ratioLevels();
    RowReader rows(pairs);
    for (std::size_t i = 0; i < n; ++i) {
        forNeighbours(p, rows, H, i, [&](std::size_t j) {
            ++c.pairs;
            const double d = bin[j] - bin[i]; // step_i / step_j = 2^(k_j - k_i)
            c.worstRatio = std::max(c.worstRatio, std::ldexp(1.0, static_cast<int>(std::abs(d))));
            if (d > LR) {
                ++c.violations;
                if (seen[i] || seen[j]) ++c.violationsSeen;
            }
        });
    }
    return c;
}

} // namespace shizuku
