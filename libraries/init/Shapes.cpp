// Built-in shapes: box and sphere (a disc in 2D, an interval in 1D).
#include "init/Shape.hpp"

#include <fmt/format.h>

namespace shizuku {

ShapeRegistry& shapeRegistry() {
    static ShapeRegistry registry("region");
    return registry;
}

namespace {

std::array<double, 3> point(const Params& p, const std::string& key, int dim) {
    auto v = p.reals(key);
    if (v.size() != static_cast<std::size_t>(dim)) {
        throw p.error(key, fmt::format("expected {} coordinates (dimension {}), got {}", dim, dim, v.size()));
    }
    std::array<double, 3> x{0, 0, 0};
    for (int k = 0; k < dim; ++k) x[k] = v[k];
    return x;
}

class Box final : public Shape {
public:
    Box(std::array<double, 3> lo, std::array<double, 3> hi, int dim) : lo_(lo), hi_(hi), dim_(dim) {}
    bool contains(const std::array<double, 3>& x) const override {
        for (int k = 0; k < dim_; ++k) {
            if (x[k] < lo_[k] || x[k] >= hi_[k]) return false;
        }
        return true;
    }
    void bounds(std::array<double, 3>& lo, std::array<double, 3>& hi) const override {
        lo = lo_;
        hi = hi_;
    }
    bool fitsLattice() const override { return true; }
    std::string describe() const override { return "box"; }

private:
    std::array<double, 3> lo_, hi_;
    int dim_;
};

class Sphere final : public Shape {
public:
    Sphere(std::array<double, 3> c, double r, int dim) : c_(c), r_(r), dim_(dim) {}
    bool contains(const std::array<double, 3>& x) const override {
        double d2 = 0;
        for (int k = 0; k < dim_; ++k) d2 += (x[k] - c_[k]) * (x[k] - c_[k]);
        return d2 < r_ * r_;
    }
    void bounds(std::array<double, 3>& lo, std::array<double, 3>& hi) const override {
        for (int k = 0; k < 3; ++k) {
            lo[k] = c_[k] - (k < dim_ ? r_ : 0);
            hi[k] = c_[k] + (k < dim_ ? r_ : 0);
        }
    }
    std::string describe() const override { return "sphere"; }

private:
    std::array<double, 3> c_;
    double r_;
    int dim_;
};

SHIZUKU_REGISTER(shapeRegistry(),
    {"box", "axis-aligned box [min, max)",
     {ParamSpec::requiredReals("min", "lower corner"), ParamSpec::requiredReals("max", "upper corner")},
     [](const Params& p, int dim) -> std::unique_ptr<Shape> {
         auto lo = point(p, "min", dim), hi = point(p, "max", dim);
         for (int k = 0; k < dim; ++k) {
             if (!(hi[k] > lo[k])) throw p.error("max", fmt::format("max[{}] must exceed min[{}]", k, k));
         }
         return std::make_unique<Box>(lo, hi, dim);
     }});

SHIZUKU_REGISTER(shapeRegistry(),
    {"sphere", "ball of given centre and radius (disc in 2D)",
     {ParamSpec::requiredReals("centre", "centre"), ParamSpec::requiredReal("radius", "radius").above(0)},
     [](const Params& p, int dim) -> std::unique_ptr<Shape> {
         return std::make_unique<Sphere>(point(p, "centre", dim), p.real("radius"), dim);
     }});

} // namespace
} // namespace shizuku
