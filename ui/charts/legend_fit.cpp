#include "charts/legend_fit.hpp"

#include <QChart>
#include <QFontMetrics>
#include <QLegend>

namespace talus::ui {

namespace {
// A marker's square, the gaps around it and between entries, as Qt's legend lays them out (measured on
// Qt 6.4 with its default font: about 28 px beside each label).
constexpr int kMarkerAndGapsPx = 28;
// The chart's own margins and the legend's frame.
constexpr int kChartMarginsPx = 24;
}  // namespace

void fit_legend(QChart& chart, const QStringList& entries, int width_px) {
    QLegend* legend = chart.legend();
    const QFontMetrics metrics(legend->font());
    int needed_px = kChartMarginsPx;
    for (const QString& entry : entries) {
        needed_px += metrics.horizontalAdvance(entry) + kMarkerAndGapsPx;
    }
    const Qt::Alignment wanted = needed_px <= width_px ? Qt::AlignBottom : Qt::AlignRight;
    if (legend->alignment() != wanted) {
        legend->setAlignment(wanted);
    }
}

void relayout_legend(QChart& chart) {
    QLegend* legend = chart.legend();
    const Qt::Alignment alignment = legend->alignment();
    legend->setAlignment(alignment == Qt::AlignBottom ? Qt::AlignRight : Qt::AlignBottom);
    legend->setAlignment(alignment);
}

}  // namespace talus::ui
