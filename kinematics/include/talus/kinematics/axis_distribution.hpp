#pragma once
// What a violin plot of one coordinate of a workspace needs: extremes, quantiles and a density histogram.
#include <array>
#include <span>
#include <vector>

namespace talus::kinematics {

struct AxisDistribution {
    double min = 0.0;
    double max = 0.0;
    /// Quantiles at kQuantileLevels, by linear interpolation between order statistics.
    std::array<double, 5> quantiles{};
    static constexpr std::array<double, 5> kQuantileLevels{0.05, 0.25, 0.5, 0.75, 0.95};
    /// Histogram over [histogram_lo, histogram_hi] in equal bins; density integrates to 1.
    double histogram_lo = 0.0;
    double histogram_hi = 0.0;
    std::vector<double> density;
};

/// The distribution of the same values negated (a platform axis seen from the foot whose clinical angle is
/// its negative; foot_side.hpp).
AxisDistribution mirrored(const AxisDistribution& distribution);

/// Over values that may come in any order; empty input gives an all-zero distribution with no bins.
AxisDistribution distribution_of(std::span<const double> values, int histogram_bins = 30);

}  // namespace talus::kinematics
