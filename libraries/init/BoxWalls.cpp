// The `boxWalls` shape: the walls of a box-shaped tank, as a layer of given thickness around the
// cavity [min, max), with any faces left open (a tank's top). Filled on the lattice like every
// region, it gives the wall particles of the `walls` effect:
//
//   - shape: {type: boxWalls, min: [0, 0], max: [1, 1], thickness: 0.1, open: [yMax]}
//     spacing: 0.025
//     material: wall
//
// The layer extends past the cavity in every closed direction, so its edges and corners are
// full blocks of particles (no gap where two walls meet). With min, max on the fluid's lattice
// and thickness a whole number of spacings, the wall lattice continues the fluid's one: the first
// wall layer sits half a spacing outside the wall surface, as the first fluid layer sits inside.
// The thickness must cover the kernel support H = γ h of the fluid next to the wall.
#include "init/Shape.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace shizuku {

namespace {

const std::vector<std::string> faceNames = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};

class BoxWalls final : public Shape {
public:
    BoxWalls(std::array<double, 3> lo, std::array<double, 3> hi, double thickness, std::array<bool, 6> open, int dim)
        : in_lo_(lo), in_hi_(hi), dim_(dim) {
        out_lo_ = lo;
        out_hi_ = hi;
        for (int k = 0; k < dim; ++k) {
            if (!open[2 * k]) out_lo_[k] -= thickness;
            if (!open[2 * k + 1]) out_hi_[k] += thickness;
        }
    }
    bool contains(const std::array<double, 3>& x) const override {
        bool inOuter = true, inCavity = true;
        for (int k = 0; k < dim_; ++k) {
            inOuter = inOuter && x[k] >= out_lo_[k] && x[k] < out_hi_[k];
            inCavity = inCavity && x[k] >= in_lo_[k] && x[k] < in_hi_[k];
        }
        return inOuter && !inCavity;
    }
    void bounds(std::array<double, 3>& lo, std::array<double, 3>& hi) const override {
        lo = out_lo_;
        hi = out_hi_;
    }
    bool fitsLattice() const override { return true; }
    std::string describe() const override { return "boxWalls"; }

private:
    std::array<double, 3> in_lo_, in_hi_, out_lo_, out_hi_;
    int dim_;
};

std::array<double, 3> corner(const Params& p, const std::string& key, int dim) {
    auto v = p.reals(key);
    if (v.size() != static_cast<std::size_t>(dim)) {
        throw p.error(key, fmt::format("expected {} coordinates (dimension {}), got {}", dim, dim, v.size()));
    }
    std::array<double, 3> x{0, 0, 0};
    std::copy(v.begin(), v.end(), x.begin());
    return x;
}

SHIZUKU_REGISTER(shapeRegistry(),
    {"boxWalls",
     "walls of a box tank: the layer of given thickness around the cavity [min, max), faces optionally open",
     {ParamSpec::requiredReals("min", "lower corner of the cavity (the inner wall surfaces)"),
      ParamSpec::requiredReals("max", "upper corner of the cavity"),
      ParamSpec::requiredReal("thickness", "wall thickness: a whole number of spacings, at least the kernel support")
          .above(0),
      ParamSpec::words("open", {}, "faces without a wall: xMin, xMax, yMin, yMax, zMin, zMax")},
     [](const Params& p, int dim) -> std::unique_ptr<Shape> {
         auto lo = corner(p, "min", dim), hi = corner(p, "max", dim);
         for (int k = 0; k < dim; ++k) {
             if (!(hi[k] > lo[k])) throw p.error("max", fmt::format("max[{}] must exceed min[{}]", k, k));
         }
         std::array<bool, 6> open{};
         for (const auto& face : p.words("open")) {
             auto it = std::find(faceNames.begin(), faceNames.begin() + 2 * dim, face);
             if (it == faceNames.begin() + 2 * dim) {
                 std::vector<std::string> valid(faceNames.begin(), faceNames.begin() + 2 * dim);
                 throw p.error("open", fmt::format("unknown face '{}'{}. Faces in {}D: {}", face,
                                                   didYouMean(face, valid), dim, joinNames(valid)));
             }
             open[it - faceNames.begin()] = true;
         }
         return std::make_unique<BoxWalls>(lo, hi, p.real("thickness"), open, dim);
     }});

} // namespace
} // namespace shizuku
