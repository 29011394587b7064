#include "physics/artificialViscosity/ViscositySwitch.hpp"

#include "core/FieldNames.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace shizuku {

void ViscositySwitch::declareFields(Particles& p) const {
    if (kind_ == Kind::cullenDehnen) p.addScalar(previousDivergence, false);
}

void ViscositySwitch::advance(Particles& p, const char* alphaField, const double* div, double time,
                              const double* curl, const double* density) {
    double* alpha = p.scalar(alphaField);
    const std::size_t n = p.size();
    if (kind_ == Kind::cullenDehnen && !curl) throw std::logic_error("the Cullen & Dehnen switch needs |curl v|");
    if (kind_ == Kind::cullenDehnen && gravityG_ > 0 && !density) {
        throw std::logic_error("the Cullen & Dehnen switch without self-gravity's part needs the density");
    }
    if (std::isnan(lastTime_)) {
        // First evaluation: a fresh run starts at α_min (the field is zero); a restarted run or
        // initial particles that carry α keep theirs. No earlier ∇·v: its time derivative is 0.
        for (std::size_t i = 0; i < n; ++i) alpha[i] = std::clamp(alpha[i], alphaMin_, alphaMax_);
        if (kind_ == Kind::cullenDehnen) std::copy(div, div + n, p.scalar(previousDivergence));
        lastTime_ = time;
        return;
    }
    const double dt = time - lastTime_;
    lastTime_ = time;
    if (!(dt > 0)) return;
    if (kind_ == Kind::cullenDehnen) {
        advanceCullenDehnen(p, alpha, div, curl, density, dt);
    } else {
        advanceMorrisMonaghan(p, alpha, div, dt);
    }
}

void ViscositySwitch::advanceMorrisMonaghan(Particles& p, double* alpha, const double* div, double dt) const {
    const double* h = p.scalar(field::smoothingLength);
    const double* c = p.scalar(field::soundSpeed);
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        const double rate = decay_ * c[i] / h[i]; // 1/τ
        const double source = std::max(-div[i], 0.0);
        const double total = rate + source;
        if (!(total > 0)) continue; // c = 0 and no compression: nothing drives α
        const double target = (alphaMin_ * rate + alphaMax_ * source) / total;
        alpha[i] = target + (alpha[i] - target) * std::exp(-total * dt);
    }
}

void ViscositySwitch::advanceCullenDehnen(Particles& p, double* alpha, const double* div, const double* curl,
                                          const double* rho, double dt) const {
    const double* h = p.scalar(field::smoothingLength);
    const double* c = p.scalar(field::soundSpeed);
    double* previous = p.scalar(previousDivergence);
    const std::size_t n = p.size();
    const double fourPiG = 4 * std::numbers::pi * gravityG_; // 0: gravity's part kept
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        // max(-(d(∇·v)/dt - ∇·g), 0), ∇·g = -4πGρ where self-gravity's part is removed
        const double gravity = fourPiG > 0 ? fourPiG * rho[i] : 0.0;
        const double growth = std::max(-(div[i] - previous[i]) / dt - gravity, 0.0);
        previous[i] = div[i];
        const double d2 = div[i] * div[i], w2 = curl[i] * curl[i];
        const double xi = d2 + w2 > 0 ? d2 / (d2 + w2) : 1.0; // no shear to tell from a shock
        const double s = h[i] * h[i] * xi * growth; // a squared velocity, against c²
        const double local = s > 0 ? std::max(alphaMin_, alphaMax_ * s / (s + c[i] * c[i])) : alphaMin_;
        if (alpha[i] < local) {
            alpha[i] = local;
        } else {
            alpha[i] = local + (alpha[i] - local) * std::exp(-decay_ * c[i] / h[i] * dt);
        }
    }
}

} // namespace shizuku
