#include "round_ticks.hpp"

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

void use_round_ticks(QValueAxis& axis, int parts) {
    const double step = round_step(axis.max() - axis.min(), parts);
    axis.setTickType(QValueAxis::TicksDynamic);
    axis.setTickAnchor(0.0);
    axis.setTickInterval(step);
    axis.setLabelFormat(step < 1.0 ? QStringLiteral("%.1f") : QStringLiteral("%.0f"));
}

}  // namespace talus::ui
