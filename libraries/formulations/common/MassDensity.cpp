#include "formulations/common/MassDensity.hpp"

#include "core/FieldNames.hpp"
#include "sph/KernelSum.hpp"

namespace shizuku {

void computeMassDensity(const StepContext& ctx) {
    Particles& p = ctx.particles;
    kernelSum(ctx, p.scalar(field::mass), p.scalar(field::massDensity));
}

ParamSpec viscosityDensityParam(const std::string& own, const std::string& ownDensity) {
    return ParamSpec::word("viscosityDensity", own,
                           "density the artificial viscosity uses: mass: sum m W (standard SPH's, what its pair "
                           "terms assume; needed for strong shocks into cold gas); " + own + ": " + ownDensity +
                               " (switches the viscosity off between cold and hot gas)",
                           {"mass", own});
}

} // namespace shizuku
