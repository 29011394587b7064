// The liquid capabilities the formulations' start-up checks ask (issue #17 item 3): whether P is
// 0 at the reference density (ydisph's warning) and the tension at a free surface's summation
// density (standardSPH's warning), from the contract alone, for the built-in models.
#include "EosTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace shizuku::test {
namespace {

TEST(FreeSurfaceCapabilities, taitWithTensionPullsAtTheSurfaceDensity) {
    auto eos = makeEos("{type: tait, rho0: 1000, c0: 1400, gamma: 7}");
    EXPECT_TRUE(eos->zeroPressureAtReference());
    const auto tension = eos->tensionBelowReference(0.6);
    ASSERT_TRUE(tension.has_value());
    const double B = 1000.0 * 1400 * 1400 / 7;
    EXPECT_NEAR(*tension, B * (std::pow(0.6, 7) - 1), 1e-9 * B); // -2.72e8
}

TEST(FreeSurfaceCapabilities, taitWithNoTensionHasNone) {
    auto eos = makeEos("{type: tait, rho0: 1000, c0: 1400, noTension: true}");
    EXPECT_TRUE(eos->zeroPressureAtReference());
    EXPECT_FALSE(eos->tensionBelowReference(0.6).has_value());
}

TEST(FreeSurfaceCapabilities, linearEosIsALiquidWithoutTension) {
    auto eos = makeEos("{type: linear, rho0: 1, P0: 100}");
    EXPECT_TRUE(eos->zeroPressureAtReference());
    EXPECT_FALSE(eos->tensionBelowReference(0.6).has_value());
}

TEST(FreeSurfaceCapabilities, gasesAreNeither) {
    for (const char* yaml : {"{type: idealGas, gamma: 1.4}", "{type: isothermal, c0: 1}"}) {
        auto eos = makeEos(yaml);
        EXPECT_FALSE(eos->zeroPressureAtReference()) << yaml;
        EXPECT_FALSE(eos->tensionBelowReference(0.6).has_value()) << yaml;
    }
}

} // namespace
} // namespace shizuku::test
