#include "talus/kinematics/axis_distribution.hpp"

#include <algorithm>
#include <cmath>

#include "axis_distribution_weighted.hpp"

namespace talus::kinematics {

AxisDistribution distribution_of(std::span<const double> values, int histogram_bins) {
    std::vector<double> sorted(values.begin(), values.end());
    std::sort(sorted.begin(), sorted.end());
    const std::vector<std::int64_t> ones(sorted.size(), 1);
    return detail::distribution_of_sorted_counts(sorted, ones, histogram_bins);
}

namespace detail {

namespace {

// The k-th order statistic (0-based) of values[i] repeated counts[i] times.
double order_statistic(std::span<const double> values, std::span<const std::int64_t> counts, std::int64_t k) {
    std::int64_t seen = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        seen += counts[i];
        if (k < seen) {
            return values[i];
        }
    }
    return values.back();
}

}  // namespace

AxisDistribution distribution_of_sorted_counts(std::span<const double> values,
                                               std::span<const std::int64_t> counts, int histogram_bins) {
    AxisDistribution result;
    std::int64_t total = 0;
    double lo = 0.0, hi = 0.0;
    bool any = false;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (counts[i] == 0) {
            continue;
        }
        total += counts[i];
        hi = values[i];
        if (!any) {
            lo = values[i];
            any = true;
        }
    }
    if (!any) {
        return result;
    }
    result.min = lo;
    result.max = hi;
    for (std::size_t q = 0; q < result.quantiles.size(); ++q) {
        const double position = AxisDistribution::kQuantileLevels[q] * static_cast<double>(total - 1);
        const auto below = static_cast<std::int64_t>(std::floor(position));
        const double low_value = order_statistic(values, counts, below);
        const double high_value = order_statistic(values, counts, std::min(below + 1, total - 1));
        result.quantiles[q] = low_value + (position - static_cast<double>(below)) * (high_value - low_value);
    }
    const int bins = std::max(1, histogram_bins);
    result.histogram_lo = lo;
    result.histogram_hi = hi;
    result.density.assign(bins, 0.0);
    const double width = (hi - lo) / bins;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (counts[i] == 0) {
            continue;
        }
        const int bin = width > 0.0 ? std::min(bins - 1, static_cast<int>((values[i] - lo) / width)) : 0;
        result.density[bin] += static_cast<double>(counts[i]);
    }
    for (double& density : result.density) {
        // A density integrates to one over [lo, hi]; a single-valued axis is one bin of unit mass.
        density /= static_cast<double>(total) * (width > 0.0 ? width : 1.0);
    }
    return result;
}

}  // namespace detail
AxisDistribution mirrored(const AxisDistribution& distribution) {
    AxisDistribution out;
    out.min = -distribution.max;
    out.max = -distribution.min;
    // The levels are symmetric (0.05 with 0.95, 0.25 with 0.75): level i of -x is minus level 4 - i of x.
    for (std::size_t i = 0; i < out.quantiles.size(); ++i) {
        out.quantiles[i] = -distribution.quantiles[out.quantiles.size() - 1 - i];
    }
    out.histogram_lo = -distribution.histogram_hi;
    out.histogram_hi = -distribution.histogram_lo;
    out.density.assign(distribution.density.rbegin(), distribution.density.rend());
    return out;
}

}  // namespace talus::kinematics
