#pragma once
// The progress line's estimate of the wall time left. The first seconds of a run (first neighbour
// lists, cold caches, a start-up transient with small steps) are not representative, and a rate
// averaged from the start lags behind a run whose steps change: the estimate is the simulated time
// left over the rate of simulated time in the recent past, and none until the run is under way.
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

namespace shizuku {

class EtaEstimate {
public:
    EtaEstimate(double endTime, double wallStart) : endTime_(endTime), wallStart_(wallStart) {}

    // Seconds left at simulated time t, wall time `wall` (then remembered as a sample); none
    // before `settleSeconds` of wall time and `settleSteps` steps, or if time does not advance.
    std::optional<double> update(double t, double wall, std::uint64_t stepsDone) {
        if (wall - wallStart_ < settleSeconds || stepsDone < settleSteps) return std::nullopt;
        samples_.emplace_back(wall, t);
        while (samples_.size() > 2 && wall - samples_[1].first >= windowSeconds) samples_.pop_front();
        if (samples_.size() < 2) return std::nullopt;
        const auto [wall0, t0] = samples_.front();
        if (!(t > t0) || !(wall > wall0)) return std::nullopt;
        return (endTime_ - t) / ((t - t0) / (wall - wall0));
    }

    static constexpr double settleSeconds = 2;  // wall seconds before the first sample
    static constexpr std::uint64_t settleSteps = 5;
    static constexpr double windowSeconds = 30; // the rate is measured over about this much wall time

private:
    double endTime_, wallStart_;
    std::deque<std::pair<double, double>> samples_; // (wall, simulated time)
};

} // namespace shizuku
