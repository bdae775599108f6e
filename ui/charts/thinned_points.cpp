#include "charts/thinned_points.hpp"

#include <algorithm>
#include <cmath>

namespace talus::ui {

QList<QPointF> thinned_points(std::span<const double> time_s, std::span<const double> values,
                              std::size_t max_points) {
    QList<QPointF> points;
    const std::size_t count = std::min(time_s.size(), values.size());
    const auto point = [&](std::size_t i) {
        return QPointF(time_s[i], std::isfinite(values[i]) ? values[i] : qQNaN());
    };
    if (count <= max_points) {
        points.reserve(static_cast<qsizetype>(count));
        for (std::size_t i = 0; i < count; ++i) {
            points.append(point(i));
        }
        return points;
    }
    const std::size_t buckets = max_points / 2;
    points.reserve(static_cast<qsizetype>(max_points));
    for (std::size_t bucket = 0; bucket < buckets; ++bucket) {
        const std::size_t begin = bucket * count / buckets;
        const std::size_t end = std::max(begin + 1, (bucket + 1) * count / buckets);
        std::size_t low = begin;
        std::size_t high = begin;
        for (std::size_t i = begin; i < end; ++i) {
            // A non-finite value (a pose the statics refuse) is kept: the gap must show.
            if (!std::isfinite(values[i])) {
                low = high = i;
                break;
            }
            low = values[i] < values[low] ? i : low;
            high = values[i] > values[high] ? i : high;
        }
        for (std::size_t i : {std::min(low, high), std::max(low, high)}) {
            points.append(point(i));
        }
    }
    return points;
}

}  // namespace talus::ui
