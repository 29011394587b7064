#include "simulation/functions/PointInterpolation.hpp"

#include "core/FieldNames.hpp"

#include <cmath>
#include <limits>

namespace shizuku {

PointInterpolation::PointInterpolation(const Particles& p, const NeighbourSearch& search, const Kernel& kernel,
                                       std::vector<char> included)
    : p_(p), search_(search), kernel_(kernel), included_(std::move(included)) {}

double PointInterpolation::at(const std::array<double, 3>& x, const std::vector<const double*>& values,
                              double* out) const {
    const int dim = p_.dim();
    const double gamma = kernel_.supportRatio(dim);
    const double* pos[3] = {nullptr, nullptr, nullptr};
    for (int k = 0; k < dim; ++k) pos[k] = p_.component(field::position, k);
    const double* m = p_.scalar(field::mass);
    const double* rho = p_.scalar(field::density);
    const double* h = p_.scalar(field::smoothingLength);
    const auto& material = p_.materials();
    const std::size_t real = p_.size();
    std::vector<double> sums(values.size(), 0.0);
    double weight = 0;
    withKernel(kernel_, dim, [&]<class K, int D>() {
        search_.grid().forEachCandidate(x.data(), [&](std::uint32_t j) {
            // A ghost (periodic image) is its owner shifted: its values are read from the owner,
            // which holds them as of now (a ghost's copy may be a step old).
            const std::size_t o = j < real ? j : p_.ghostOwner(j);
            const int mj = material[o];
            if (mj < 0 || static_cast<std::size_t>(mj) >= included_.size() || !included_[mj]) return;
            double r2 = 0;
            for (int k = 0; k < D; ++k) {
                const double d = x[k] - pos[k][j];
                r2 += d * d;
            }
            const double H = gamma * h[o];
            if (!(r2 < H * H)) return;
            const double w = m[o] / rho[o] * kernelW<K, D>(std::sqrt(r2), 1.0 / H);
            weight += w;
            for (std::size_t k = 0; k < values.size(); ++k) sums[k] += w * values[k][o];
        });
    });
    if (out) {
        for (std::size_t k = 0; k < values.size(); ++k) {
            out[k] = weight > 0 ? sums[k] / weight : std::numeric_limits<double>::quiet_NaN();
        }
    }
    return weight;
}

} // namespace shizuku
