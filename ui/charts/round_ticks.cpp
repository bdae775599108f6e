#include "charts/round_ticks.hpp"

#include <cmath>

#include <QValueAxis>

namespace talus::ui {

double round_step(double span, int parts) {
    const double raw = span / parts;
    if (!(raw > 0.0) || !std::isfinite(raw)) {
        return 1.0;
    }
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double multiple : {1.0, 2.0, 5.0}) {
        if (raw <= multiple * power) {
            return multiple * power;
        }
    }
    return 10.0 * power;
}

void set_range_with_round_ticks(QValueAxis& axis, double min, double max, int parts) {
    const double step = round_step(max - min, parts);
    // A handful of fixed ticks while the range and the step change, then the dynamic ticks at once right.
    axis.setTickType(QValueAxis::TicksFixed);
    axis.setRange(min, max);
    axis.setTickAnchor(0.0);
    axis.setTickInterval(step);
    axis.setLabelFormat(step < 1.0 ? QStringLiteral("%.1f") : QStringLiteral("%.0f"));
    axis.setTickType(QValueAxis::TicksDynamic);
}

}  // namespace talus::ui
