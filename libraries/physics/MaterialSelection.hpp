#pragma once
// The materials an effect's `materials` key names (empty: all), for effects whose pairs take part
// only between listed materials (densityDiffusion, artificialConductivity: walls left out).
// Checked against constant/materials at start-up (check), resolved to a per-material flag on first
// use, and turned into a 1-or-0 factor per particle, real and ghost, for the pair loops to
// multiply by: no test in the vectorised loop.
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/ResizeExact.hpp"
#include "eos/Materials.hpp"
#include "sph/StepContext.hpp"

#include <string>
#include <vector>

namespace shizuku {

class MaterialSelection {
public:
    MaterialSelection(std::vector<std::string> names, Dictionary where)
        : names_(std::move(names)), where_(std::move(where)) {}
    bool all() const { return names_.empty(); }
    // "all" or the names, for an effect's describe().
    std::string describe() const { return names_.empty() ? std::string("all") : joinNames(names_); }
    // An unknown name is an input error at the effect's `materials` key.
    void check(const Materials& materials) const {
        for (const auto& name : names_) materials.index(name, where_, "materials");
    }
    // factor[k] = 1 where particle k's material takes part, 0 elsewhere, for all p.total() slots.
    void fill(const StepContext& ctx, std::vector<double>& factor) {
        if (flags_.empty()) {
            flags_.assign(ctx.materials.names().size(), names_.empty() ? 1 : 0);
            for (const auto& name : names_) flags_[ctx.materials.index(name, where_, "materials")] = 1;
        }
        const auto& mat = ctx.particles.materials();
        const std::size_t total = ctx.particles.total();
        resizeExact(factor, total);
        const char* on = flags_.data();
#pragma omp parallel for schedule(static)
        for (std::size_t k = 0; k < total; ++k) factor[k] = on[mat[k]] ? 1.0 : 0.0;
    }

private:
    std::vector<std::string> names_;
    Dictionary where_;
    std::vector<char> flags_; // per material index, once resolved
};

} // namespace shizuku
