#pragma once
// A trace thinned for drawing: more points than pixels only costs time, so a long trace keeps, per bucket,
// the pair of its lowest and highest value in time order (the peaks stay visible). A non-finite value is
// kept as a gap (a NaN point, which Qt Charts draws nothing to or from), never averaged away.
#include <cstddef>
#include <span>

#include <QList>
#include <QPointF>

namespace talus::ui {

inline constexpr std::size_t kMaxPointsPerTrace = 2000;

/// The points (time_s[i], values[i]) of the shorter of the two spans, at most max_points of them.
QList<QPointF> thinned_points(std::span<const double> time_s, std::span<const double> values,
                              std::size_t max_points = kMaxPointsPerTrace);

}  // namespace talus::ui
