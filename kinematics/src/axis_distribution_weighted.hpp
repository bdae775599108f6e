#pragma once
// The distribution of values on a grid given how often each grid value occurs: what the sweeps produce
// without keeping millions of points.
#include <cstdint>
#include <span>

#include "talus/kinematics/axis_distribution.hpp"

namespace talus::kinematics::detail {

/// values ascending; counts[i] occurrences of values[i].
AxisDistribution distribution_of_sorted_counts(std::span<const double> values,
                                               std::span<const std::int64_t> counts, int histogram_bins);

}  // namespace talus::kinematics::detail
