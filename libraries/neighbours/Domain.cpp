#include "neighbours/Domain.hpp"

#include "core/FieldNames.hpp"

#include <cmath>
#include <fmt/format.h>

namespace shizuku {

Domain Domain::fromDictionary(const Dictionary& dict, int dim) {
    Domain d;
    d.dim = dim;
    auto lo = dict.get<std::vector<double>>("min");
    auto hi = dict.get<std::vector<double>>("max");
    auto per = dict.get<std::vector<bool>>("periodic", std::vector<bool>(dim, false));
    auto checkSize = [&](std::size_t n, const char* key) {
        if (n != static_cast<std::size_t>(dim)) {
            throw dict.error(key, fmt::format("expected {} entries (one per dimension), got {}", dim, n));
        }
    };
    checkSize(lo.size(), "min");
    checkSize(hi.size(), "max");
    checkSize(per.size(), "periodic");
    for (int k = 0; k < dim; ++k) {
        // An infinite box has no periodic length (fmod by inf leaves every particle where it is:
        // `periodic: [true]` silently ran non-periodic) and no cell grid. The bounds are finite
        // (Dictionary refuses .inf); their difference must be too.
        if (!std::isfinite(hi[k] - lo[k])) {
            throw dict.error("max", fmt::format("max[{}] - min[{}] = {:g} - {:g} overflows: the domain must be a finite box",
                                                k, k, hi[k], lo[k]));
        }
        if (!(hi[k] > lo[k])) {
            throw dict.error("max", fmt::format("max[{}] = {:g} must exceed min[{}] = {:g}", k, hi[k], k, lo[k]));
        }
        d.min[k] = lo[k];
        d.max[k] = hi[k];
        d.periodic[k] = per[k];
    }
    return d;
}

bool Domain::anyPeriodic() const {
    for (int k = 0; k < dim; ++k) {
        if (periodic[k]) return true;
    }
    return false;
}

void Domain::wrap(Particles& p) const {
    for (int k = 0; k < dim; ++k) {
        if (!periodic[k]) continue;
        double* x = p.component(field::position, k);
        const double L = length(k), lo = min[k], hi = max[k];
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (x[i] >= lo && x[i] < hi) continue;
            if (!std::isfinite(x[i])) continue; // NaN/inf: left for the caller's checks
            // fmod is exact, so a position far outside (a particle that flew off) still lands in
            // the box; s - L·floor(s/L) loses all digits there and can leave it outside.
            double s = std::fmod(x[i] - lo, L);
            if (s < 0) s += L;
            double w = lo + s;
            // Round-off of s + L or lo + s can land exactly on max: the largest value below it
            // is the same point of the periodic box to within one ulp.
            if (!(w < hi)) w = std::nextafter(hi, lo);
            if (w < lo) w = lo;
            x[i] = w;
        }
    }
}

} // namespace shizuku
