#pragma once
// Where a chart's legend goes: below the plot when every entry fits on one line there, beside it (one entry
// a line) when not. Qt elides legend entries that do not fit ("measured (do…"), which on a narrow plot, or
// in Spanish, leaves entries nobody can read.
#include <QStringList>

class QChart;

namespace talus::ui {

/// Puts `chart`'s legend below the plot if `entries` (the names its legend shows) fit in `width_px` on one
/// line in the legend's font, else to the right. The chart says which entries it shows: a marker's own
/// visibility also goes false whenever the chart is hidden, so it cannot tell. Call it when the chart is
/// resized and when its entries change.
void fit_legend(QChart& chart, const QStringList& entries, int width_px);

/// Lays the legend out again after a marker was shown or hidden: Qt 6.4 keeps the old positions until the
/// legend's alignment changes, and draws a marker shown again over its neighbour's label.
void relayout_legend(QChart& chart);

}  // namespace talus::ui
