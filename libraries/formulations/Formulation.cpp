#include "formulations/Formulation.hpp"

#include "core/FieldNames.hpp"

namespace shizuku {

FormulationRegistry& formulationRegistry() {
    static FormulationRegistry registry("formulation");
    return registry;
}

void declareCommonFields(Particles& p) {
    p.addVector(field::velocity, true);
    p.addVector(field::acceleration, false);
    p.addScalar(field::mass, true);
    p.addScalar(field::density, true);
    p.addScalar(field::pressure, true);
    p.addScalar(field::internalEnergy, true);
    p.addScalar(field::energyRate, false);
    p.addScalar(field::smoothingLength, true);
    p.addScalar(field::soundSpeed, false);
    p.addScalar(field::signalVelocity, false);
    p.addScalar(field::kernelSum, false);
    p.addScalar(field::kernelSumDh, false);
}

} // namespace shizuku
