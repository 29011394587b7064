#pragma once
// The benchmarks' jittered periodic lattice (neighbour rebuild, density pass, candidate search).
#include "core/FieldNames.hpp"
#include "core/Particles.hpp"
#include "neighbours/Domain.hpp"

#include <cstdint>
#include <random>
#include <vector>

namespace shizuku::bench {

// A jittered periodic lattice in the unit box, `side` per dimension, density 1, h from eta = 1.2348.
struct Lattice {
    Particles p{3};
    Domain domain;
    std::vector<double> h;
    explicit Lattice(int side) {
        const std::size_t n = static_cast<std::size_t>(side) * side * side;
        p.addScalar(field::mass);
        p.resize(n);
        domain.dim = 3;
        for (int k = 0; k < 3; ++k) {
            domain.max[k] = 1;
            domain.periodic[k] = true;
        }
        std::mt19937_64 rng(1);
        std::uniform_real_distribution<double> u(-0.1, 0.1);
        const double dx = 1.0 / side;
        std::size_t i = 0;
        for (int c = 0; c < side; ++c) {
            for (int b = 0; b < side; ++b) {
                for (int a = 0; a < side; ++a, ++i) {
                    const int idx[3] = {a, b, c};
                    for (int k = 0; k < 3; ++k) p.component(field::position, k)[i] = (idx[k] + 0.5 + u(rng)) * dx;
                    p.scalar(field::mass)[i] = dx * dx * dx;
                    p.ids()[i] = static_cast<std::int64_t>(i);
                }
            }
        }
        h.assign(n, 1.2348 * dx);
    }
};

} // namespace shizuku::bench
