#include "simulation/InitialParticleChecks.hpp"

#include "core/Error.hpp"
#include "core/FieldNames.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

namespace shizuku {

namespace {
// The smallest value a field may have where the file gives it.
struct Floor {
    const char* field;
    double min;
    bool open; // min itself excluded
    const char* why;
};
constexpr Floor floors[] = {
    {field::mass, 0, true, "every particle needs a positive mass"},
    {field::internalEnergy, 0, false, "an internal energy cannot be negative"},
    {field::density, 0, false, "a density cannot be negative (0: computed by the run)"},
    {field::smoothingLength, 0, false, "a smoothing length cannot be negative (0: guessed by the run)"},
};
} // namespace

void checkInitialParticles(const std::filesystem::path& file, const Particles& p,
                           const std::vector<char>& energyChecked) {
    const std::size_t n = p.size();
    if (n == 0) {
        throw InputError(file.string(), 0, "", "holds no particles: a run needs at least one (run sphInit on the case)");
    }
    auto fail = [&](const std::string& name, std::size_t i, const std::string& what) {
        throw InputError(file.string(), 0, name, fmt::format("particle id {} (index {}): {}", p.ids()[i], i, what));
    };
    for (const auto& name : p.fieldNames()) {
        const Field& f = p.field(name);
        const int components = f.vector ? p.dim() : 1;
        for (int k = 0; k < components; ++k) {
            const double* x = f.data[k].data();
            for (std::size_t i = 0; i < n; ++i) {
                if (!std::isfinite(x[i])) {
                    fail(name, i, fmt::format("{}{} = {} is not a finite number", name,
                                              f.vector ? fmt::format("[{}]", k) : std::string(), x[i]));
                }
            }
        }
    }
    for (const Floor& floor : floors) {
        if (!p.has(floor.field)) continue;
        const double* x = p.scalar(floor.field);
        // u of a material whose EOS ignores it is only an account of work and heat (Watchdog.hpp).
        const bool perMaterial = floor.field == std::string(field::internalEnergy) && !energyChecked.empty();
        for (std::size_t i = 0; i < n; ++i) {
            if (perMaterial) {
                const auto m = static_cast<std::size_t>(p.materials()[i]);
                if (m < energyChecked.size() && energyChecked[m] == 0) continue;
            }
            if (floor.open ? !(x[i] > floor.min) : !(x[i] >= floor.min)) {
                fail(floor.field, i, fmt::format("{} = {:g}: {}", floor.field, x[i], floor.why));
            }
        }
    }
}

} // namespace shizuku
