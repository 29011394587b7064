#include "neighbours/SmoothingLength.hpp"

#include "core/Error.hpp"
#include "core/FieldNames.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace shizuku {

ParamList SmoothingLengthSettings::params() {
    return {
        ParamSpec::real("eta", 1.2, "h = eta (m/rho)^(1/D); ~1.2 gives ~48 neighbours in 3D with the cubic spline")
            .above(0.5).atMost(4),
        ParamSpec::real("tolerance", 1e-10, "relative convergence of the h iteration").above(0).below(1e-2),
        ParamSpec::integer("maxIterations", 60, "cap on h iterations per particle").atLeast(1),
        ParamSpec::real("hMin", 0, "lower bound on h (0: none); hMin = hMax gives every particle that h").atLeast(0),
        ParamSpec::real("hMax", 0, "upper bound on h (0: none); caps h of particles flying into vacuum")
            .atLeast(0),
    };
}

SmoothingLengthSettings SmoothingLengthSettings::fromParams(const Params& p) {
    SmoothingLengthSettings s;
    s.eta = p.real("eta");
    s.tolerance = p.real("tolerance");
    s.maxIterations = static_cast<int>(p.integer("maxIterations"));
    s.hMin = p.real("hMin");
    double hMax = p.real("hMax");
    s.hMax = hMax > 0 ? hMax : std::numeric_limits<double>::infinity();
    // hMax = hMin is a constant h: no h jump at a contact where the particle spacing jumps.
    if (s.hMax < s.hMin) throw p.error("hMax", "hMax must not be below hMin");
    return s;
}

namespace {

template <int D> inline double powD(double x) {
    if constexpr (D == 1) return x;
    else if constexpr (D == 2) return x * x;
    else return x * x * x;
}

// One particle's candidates within reach, compacted, for the velocity moments (only when they
// are asked for): m_j v_ij·r_ij and the components of m_j v_ij×r_ij (z in 2D; x, y, z in 3D),
// formed while the compaction has r_ij and v_ij in registers. Four stores per candidate instead of
// seven for the separations, velocities and mass (in 3D; this part of the solve is bound by its
// memory operations), interleaved: one pointer for the compaction loop, which has few registers
// to spare.
template <int D> struct MomentScratch {
    static constexpr int T = D == 1 ? 1 : D == 2 ? 2 : 4; // dot; cross z; cross x, cross y
    std::vector<double> term;
    void reserve(std::size_t size) {
        if (term.size() < T * size) term.resize(T * size);
    }
};

// Σ_j m_j f'(q_j)/r_j (v_ij·r_ij, v_ij×r_ij) over one particle's compacted candidates (the
// terms of MomentScratch; its pad, at r = 2R, has zero terms): the velocity moments without the
// kernel's gradient norm.
struct MomentSums {
    double divergence = 0, cx = 0, cy = 0, cz = 0;
};

// One evaluation's kernel sums over a particle's compacted candidates at 1/H = invH (fs += Σ w f(q),
// gs += Σ w (D f(q) + q f'(q)), as the h solve's own loop forms them) together with the velocity
// moments' sums. Out of line, so that there is one copy of this loop: the solved particle's sums
// and moments always come from it, bit for bit the same whichever evaluation of the iteration
// made them (a particle converged at its first evaluation, as after a restart, or at its second).
// MassIsWeight: the terms lack m_j, which is the candidates' h weight w (else it is in the terms).
template <class K, int D, bool MassIsWeight>
[[gnu::noinline]] MomentSums kernelAndMomentSums(const double* __restrict r, const double* __restrict w,
                                                 const double* __restrict t, std::size_t count, double invH,
                                                 double& fsOut, double& gsOut) {
    constexpr int T = MomentScratch<D>::T;
    double fs = fsOut, gs = gsOut, sd = 0, cx = 0, cy = 0, cz = 0;
#pragma omp simd reduction(+ : fs, gs, sd, cx, cy, cz)
    for (std::size_t c = 0; c < count; ++c) {
        const double q = r[c] * invH;
        const double fq = kernels::shapeF<K, D>(q);
        const double dfq = kernels::shapeDF<K, D>(q);
        fs += w[c] * fq;
        gs += w[c] * (D * fq + q * dfq);
        const double invr = r[c] > 0 ? 1.0 / r[c] : 0.0; // r = 0 (two particles at one place): no direction
        const double wm = (MassIsWeight ? w[c] : 1.0) * dfq * invr;
        sd -= wm * t[T * c];
        if constexpr (D >= 2) cz -= wm * t[T * c + 1];
        if constexpr (D == 3) {
            cx -= wm * t[T * c + 2];
            cy -= wm * t[T * c + 3];
        }
    }
    fsOut = fs;
    gsOut = gs;
    return {sd, cx, cy, cz};
}

// The moments of particle i from its sums at 1/H = invH. The kernel's gradient norm C_D / H^(D+1)
// is formed as the kernel frame forms it (sph/PairLoop.hpp).
template <class K, int D> void writeMoments(const MomentSums& s, double invH, std::size_t i, const VelocityMoments* mom) {
    double invHD1 = invH * invH;
    if constexpr (D >= 2) invHD1 *= invH;
    if constexpr (D == 3) invHD1 *= invH;
    const double gn = kernels::norm<K, D>() * invHD1;
    mom->divergence[i] = s.divergence * gn;
    mom->curl[i] = std::sqrt(s.cx * s.cx + s.cy * s.cy + s.cz * s.cz) * gn;
}

// Moments: none, or with the mass read from the h weight (standard SPH: w = m, already stored per
// candidate), or from the mass array (every other weight).
enum class Moments { none, massIsWeight, mass };

template <class K, int D, Moments Mo>
SmoothingLengthReport solve(const Particles& p, const NeighbourSearch& search, double gamma, const double* w,
                            const SmoothingLengthSettings& set, double* h, double* sum, double* dsumdh,
                            const std::vector<std::uint32_t>* active, const VelocityMoments* mom) {
    const std::size_t n = p.size();
    const std::size_t count = active ? active->size() : n;
    const double* x[3] = {p.component(field::position, 0), D > 1 ? p.component(field::position, 1) : nullptr,
                          D > 2 ? p.component(field::position, 2) : nullptr};
    const NeighbourList& cand = search.candidates();
    // F(h) -> w_i (C f(0) / (γη)^D - 1) as h -> 0 (the self term alone): where that is >= 0, F is
    // positive for every h and no particle has a solution; the iteration would drive h to ~1e-19
    // and only report "unconverged". Too small an η for this kernel and dimension is an error.
    const double selfRatio = kernels::norm<K, D>() * kernels::shapeF<K, D>(0.0) / std::pow(gamma * set.eta, D);
    if (n > 0 && selfRatio >= 1) {
        const double etaMin = std::pow(kernels::norm<K, D>() * kernels::shapeF<K, D>(0.0), 1.0 / D) / gamma;
        throw RunError(fmt::format("smoothing length: eta = {:g} is too small for the {} kernel in {}D: a "
                                   "particle's own kernel contribution alone exceeds its weight, so h has no "
                                   "solution. Use eta > {:.3f} (1.2 is usual)",
                                   set.eta, K::name, D, etaMin));
    }
    SmoothingLengthReport report;
    std::size_t capped = 0, unconverged = 0;
    std::uint64_t neighbours = 0, iterations = 0;
    int maxIt = 0;
    bool needLarger = false;
    const double invEtaD = 1.0 / powD<D>(set.eta);
    const double f0 = kernels::shapeF<K, D>(0.0);
    // A Newton step of relative size δ leaves an error of order δ², so the evaluation after a step
    // below sqrt(tolerance) is the last one (its own step is then below the tolerance).
    const double foldStep = std::sqrt(set.tolerance);

    // worst: the lowest unconverged index, the same particle for any thread count.
    std::size_t worst = std::numeric_limits<std::size_t>::max();
#pragma omp parallel reduction(+ : capped, unconverged, neighbours, iterations) reduction(max : maxIt) reduction(|| : needLarger) \
    reduction(min : worst)
    {
        std::vector<double> rs, ws; // candidate distances and weights, gathered once per particle
        MomentScratch<D> ms;
        RowReader rows(cand);
        // Guided (see PairLoop.hpp): balances cores of unequal speed and keeps each thread's
        // particles contiguous. Each particle's result does not depend on which thread computes it.
#pragma omp for schedule(guided, 256)
        for (std::size_t slot = 0; slot < count; ++slot) {
            const std::size_t i = active ? (*active)[slot] : slot;
            // Candidates within the reach of i: every h this particle may take sees all of them.
            // Compacted without a branch (each candidate is written, the count advances only
            // for those within reach; scalar loads, which beat vector gathers here), then padded
            // to a multiple of the vector width with candidates at r = 2R, where every kernel is
            // exactly zero for any h the iteration may take (H <= R). So the square roots and
            // the kernel sums are vector loops without a scalar remainder (measured in 2D: the
            // remainder, one candidate at a time with the kernel's branches, cost as much as the
            // vector iterations).
            const double R = search.reach(i);
            const double R2 = R * R, far2 = 4 * R2;
            const double xi[3] = {x[0][i], D > 1 ? x[1][i] : 0.0, D > 2 ? x[2][i] : 0.0};
            const std::span<const std::uint32_t> row = rows(i);
            const std::size_t count = row.size();
            if (rs.size() < RowReader::paddedSize(count)) {
                rs.resize(RowReader::paddedSize(count));
                ws.resize(RowReader::paddedSize(count));
            }
            if constexpr (Mo != Moments::none) ms.reserve(RowReader::paddedSize(count));
            double* rw = rs.data();
            double* wv = ws.data();
            double vi[3] = {0, 0, 0};
            const double* vel[3] = {nullptr, nullptr, nullptr};
            const double* mass = nullptr;
            double* terms = nullptr;
            if constexpr (Mo != Moments::none) {
                for (int k = 0; k < D; ++k) {
                    vel[k] = mom->velocity[k];
                    vi[k] = vel[k][i];
                }
                mass = mom->mass;
                terms = ms.term.data();
            }
            std::size_t within = 0;
            for (std::size_t c = 0; c < count; ++c) {
                const std::uint32_t j = row[c];
                double r2 = 0;
                double d[3] = {0, 0, 0};
                for (int k = 0; k < D; ++k) {
                    d[k] = xi[k] - x[k][j];
                    r2 += d[k] * d[k];
                }
                if constexpr (Mo != Moments::none) {
                    double dv[3] = {0, 0, 0};
                    for (int k = 0; k < D; ++k) dv[k] = vi[k] - vel[k][j];
                    const double mj = Mo == Moments::mass ? mass[j] : 1.0; // else m_j = w_j, applied below
                    double* t = terms + MomentScratch<D>::T * within;
                    t[0] = mj * (dv[0] * d[0] + dv[1] * d[1] + dv[2] * d[2]);
                    if constexpr (D >= 2) t[1] = mj * (dv[0] * d[1] - dv[1] * d[0]);
                    if constexpr (D == 3) {
                        t[2] = mj * (dv[1] * d[2] - dv[2] * d[1]);
                        t[3] = mj * (dv[2] * d[0] - dv[0] * d[2]);
                    }
                }
                rw[within] = r2;
                wv[within] = w[j];
                within += r2 < R2;
            }
            const std::size_t m = RowReader::paddedSize(within);
            for (std::size_t c = within; c < m; ++c) {
                rw[c] = far2;
                wv[c] = 0;
                if constexpr (Mo != Moments::none) { // beyond every support: f'(q >= 1) = 0, and no terms
                    for (int t = 0; t < MomentScratch<D>::T; ++t) terms[MomentScratch<D>::T * c + t] = 0;
                }
            }
#pragma omp simd
            for (std::size_t c = 0; c < m; ++c) rw[c] = std::sqrt(rw[c]);
            const double wi = w[i];
            const double* rr = rw;
            const double* ww = wv;
            // F(h) = s(h) (h/η)^D - w_i, increasing in h where the solution is sought. The kernel
            // constants C/H^D are taken out of the sums, so the loop is a branch-free polynomial
            // in q that vectorises. Around it the iteration is a chain of dependent scalar
            // operations, so it has one division per evaluation (1/H, kept in invH for the
            // Newton step) and one per step.
            double invH = 0;
            // With the moments (only where Mo asks for them), the evaluation's loop also forms the
            // velocity moments' sums at hh into `sums` (kernelAndMomentSums), for an evaluation that
            // is expected to be the last: they then share its f'(q) and its loads of r and w instead
            // of a loop of their own after the solve.
            MomentSums sums;
            double momentsAt = -1; // the h of the last evaluation made, if it formed `sums`; else -1
            auto evaluate = [&](double hh, double& s, double& dsdh, bool withMoments = false) {
                invH = 1.0 / (gamma * hh);
                double fs = wi * f0, gs = wi * D * f0; // self term: q = 0
                if (Mo != Moments::none && withMoments) {
                    sums = kernelAndMomentSums<K, D, Mo == Moments::massIsWeight>(rr, ww, ms.term.data(), m, invH,
                                                                                 fs, gs);
                    momentsAt = hh;
                } else {
                    momentsAt = -1; // the last evaluation made had none (s and ds/dh need them too)
#pragma omp simd reduction(+ : fs, gs)
                    for (std::size_t c = 0; c < m; ++c) {
                        const double q = rr[c] * invH;
                        const double fq = kernels::shapeF<K, D>(q);
                        fs += ww[c] * fq;
                        gs += ww[c] * (D * fq + q * kernels::shapeDF<K, D>(q));
                    }
                }
                const double normHD = kernels::norm<K, D>() * powD<D>(invH);
                s = normHD * fs;
                dsdh = -gamma * normHD * invH * gs; // ∂s/∂h = γ ∂s/∂H
                return s * powD<D>(hh) * invEtaD - wi;
            };
            const double hSearch = R / gamma; // largest h whose support the candidates cover
            const double hHi = std::min(set.hMax, hSearch);
            // hMin beyond the search radius: the bracket collapses onto hHi, which then reports
            // needLargerRadius (std::clamp with lo > hi would be undefined).
            const double hLo = std::min(std::max(set.hMin, 1e-300), hHi);
            double hh = std::clamp(h[i] > 0 ? h[i] : 0.5 * hHi, hLo, hHi);
            double a = hLo, b = hHi; // bracket, tightened as F's sign is seen
            double s = 0, dsdh = 0;
            int it = 0;
            bool converged = false;
            bool sawLow = false, sawHigh = false; // F < 0 / F >= 0 seen at some iterate
            double evaluatedAt = -1; // the h that s and dsdh belong to
            // Which evaluation gets the moments: from the previous h the first Newton step lands within
            // the tolerance for most particles (2 evaluations each in the benchmark box), so the one
            // after a step below foldStep is the last. Where that guess fails (a particle converging at
            // its first evaluation, one that needs more), one more evaluation with them at the final h
            // gives them (below).
            bool fold = false;
            for (; it < set.maxIterations; ++it) {
                const double F = evaluate(hh, s, dsdh, fold);
                evaluatedAt = hh;
                if (F < 0) {
                    a = hh;
                    sawLow = true;
                } else {
                    b = hh;
                    sawHigh = true;
                }
                double dF = powD<D>(hh) * invEtaD * (dsdh + D * gamma * s * invH); // s / h = γ s / H
                double next = dF > 0 ? hh - F / dF : 0.5 * (a + b);
                // Newton left the bracket: bisect. The ends count as inside: at the root Newton's
                // step rounds to zero, next == hh == a or b, and that is convergence, not a reason
                // to jump to the middle of a bracket whose other end may be far (up to ~30 wasted
                // bisections back towards the root).
                if (!(next >= a && next <= b)) next = 0.5 * (a + b);
                if (std::abs(next - hh) < set.tolerance * hh) { // relative change below the tolerance
                    // Keep the h just evaluated: it solves the constraint to within the tolerance
                    // (Newton's step from it is smaller than that), and its sums are at hand, so no
                    // evaluation is needed after the loop. This halves the cost of a converged
                    // particle (one evaluation instead of two), the usual case from the last h.
                    converged = true;
                    break;
                }
                fold = std::abs(next - hh) < foldStep * hh;
                hh = next;
                if (b - a < set.tolerance * hh) {
                    converged = true;
                    break;
                }
            }
            // A root pinned at an end of the bracket is a cap, not a solution. Near an end that F
            // never changed sign at, F's sign there decides: with a loose tolerance the iteration
            // stops up to a relative `tolerance` short of the end, which a fixed 1e-9 test misses.
            const double nearEnd = 1e-9 + 4 * set.tolerance;
            double sEnd = 0, dEnd = 0;
            const bool atTop = hh >= hHi * (1 - 1e-9) || (!sawHigh && (!converged || hh >= hHi * (1 - nearEnd)) &&
                                                           evaluate(hHi, sEnd, dEnd) < 0);
            const bool atBottom = !atTop && set.hMin > 0 &&
                                  (hh <= hLo * (1 + 1e-9) || (!sawLow && (!converged || hh <= hLo * (1 + nearEnd)) &&
                                                              evaluate(hLo, sEnd, dEnd) >= 0));
            if (atTop) {
                hh = hHi;
                if (hHi < set.hMax) needLarger = true;
                else ++capped;
                converged = true;
            } else if (atBottom) {
                hh = hLo;
                ++capped;
                converged = true;
            }
            // The final h's sums (and moments), unless its evaluation was the last one made (and,
            // with the moments, made with them: the cap tests' evaluations above count as made).
            if constexpr (Mo != Moments::none) {
                if (hh != evaluatedAt || momentsAt != hh) evaluate(hh, s, dsdh, true);
            } else if (hh != evaluatedAt) {
                evaluate(hh, s, dsdh);
            }
            // A capped h (hMin, hMax; hMin = hMax: one h for all) does not follow the particles,
            // so the sum has no h-dependence to correct for: ∂s/∂h counts as 0 and the grad-h
            // factor is exactly 1 (du/dt is then P/ρ² dρ/dt of the fixed-h density).
            if ((atTop && !(hHi < set.hMax)) || atBottom) dsdh = 0;
            h[i] = hh;
            const double H = gamma * hh;
            for (std::size_t c = 0; c < m; ++c) neighbours += rr[c] < H;
            sum[i] = s;
            dsumdh[i] = dsdh;
            if constexpr (Mo != Moments::none) {
                writeMoments<K, D>(sums, 1.0 / H, i, mom);
            }
            maxIt = std::max(maxIt, std::min(it + 1, set.maxIterations));
            iterations += static_cast<std::uint64_t>(std::min(it + 1, set.maxIterations));
            if (!converged) {
                ++unconverged;
                worst = std::min(worst, i);
            }
        }
    }
    report.needLargerRadius = needLarger;
    report.neighbours = neighbours;
    report.capped = capped;
    report.maxIterations = maxIt;
    report.iterations = iterations;
    report.unconverged = unconverged;
    report.worstParticle = unconverged ? worst : 0;
    return report;
}

} // namespace

VelocityMoments VelocityMoments::intoFields(Particles& p) {
    VelocityMoments m;
    m.mass = p.scalar(field::mass);
    for (int k = 0; k < p.dim(); ++k) m.velocity[k] = p.component(field::velocity, k);
    m.divergence = p.scalar(field::velocityDivergence);
    m.curl = p.scalar(field::velocityCurl);
    return m;
}

SmoothingLengthReport solveSmoothingLength(const Particles& p, const NeighbourSearch& search,
                                           const Kernel& kernel, const double* weight,
                                           const SmoothingLengthSettings& settings, double* h,
                                           double* sum, double* dsumdh,
                                           const std::vector<std::uint32_t>* active,
                                           const VelocityMoments* moments) {
    const double gamma = kernel.supportRatio(p.dim());
    return withKernel(kernel, p.dim(), [&]<class K, int D>() {
        if (moments && moments->mass == weight) {
            return solve<K, D, Moments::massIsWeight>(p, search, gamma, weight, settings, h, sum, dsumdh, active, moments);
        }
        if (moments) return solve<K, D, Moments::mass>(p, search, gamma, weight, settings, h, sum, dsumdh, active, moments);
        return solve<K, D, Moments::none>(p, search, gamma, weight, settings, h, sum, dsumdh, active, nullptr);
    });
}

} // namespace shizuku
