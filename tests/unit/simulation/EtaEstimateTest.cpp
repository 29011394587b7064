// The progress line's ETA (libraries/simulation/EtaEstimate.hpp): none while the run settles, then
// from the recent rate of simulated time, so a slow start does not inflate it.
#include "simulation/EtaEstimate.hpp"

#include <gtest/gtest.h>

namespace shizuku {
namespace {

TEST(EtaEstimate, NoneBeforeTheRunHasSettled) {
    EtaEstimate eta(10.0, 0.0);
    EXPECT_FALSE(eta.update(0.1, 0.5, 100)); // half a second in
    EXPECT_FALSE(eta.update(0.2, 5.0, 2));   // too few steps
    EXPECT_FALSE(eta.update(0.3, 5.0, 100)); // the first sample: no rate yet
    EXPECT_TRUE(eta.update(0.4, 6.0, 200));
}

// Regression for a first ETA of 278 s on a 25 s run: a slow start-up (1 s of wall time for the
// first 0.01 of simulated time) followed by steady progress at 1 simulated unit per wall second.
TEST(EtaEstimate, FirstEstimateFollowsTheSteadyRateNotTheStartUp) {
    const double endTime = 20;
    EtaEstimate eta(endTime, 0.0);
    auto t = [](double wall) { return wall <= 1 ? 0.01 * wall : 0.01 + (wall - 1); };
    std::optional<double> first;
    for (double wall = 0.5; wall <= 12 && !first; wall += 0.5) first = eta.update(t(wall), wall, 1000);
    ASSERT_TRUE(first);
    const double wall = 2.5; // the first estimate comes one sample after the settling time
    EXPECT_NEAR(*first, endTime - t(wall), 1e-9);
}

TEST(EtaEstimate, UsesTheRateOfTheRecentPast) {
    EtaEstimate eta(1000.0, 0.0);
    double t = 0;
    for (double wall = 5; wall <= 100; wall += 5) {
        t += wall <= 50 ? 5.0 : 10.0; // twice as fast after 50 s
        eta.update(t, wall, 1000);
    }
    const auto left = eta.update(t + 10, 105, 1000);
    ASSERT_TRUE(left);
    // The window (30 s) lies wholly in the fast part: 10 simulated units per 5 s.
    EXPECT_NEAR(*left, (1000 - (t + 10)) / 2.0, 1e-9);
}

TEST(EtaEstimate, NoneWhenTimeDoesNotAdvance) {
    EtaEstimate eta(1.0, 0.0);
    eta.update(0.5, 3, 10);
    EXPECT_FALSE(eta.update(0.5, 4, 20));
}

} // namespace
} // namespace shizuku
