#include "charts/bounded_trace_chart.hpp"

#include <algorithm>
#include <cmath>

#include <QAreaSeries>
#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QResizeEvent>
#include <QValueAxis>

#include "charts/legend_fit.hpp"
#include "charts/round_ticks.hpp"
#include "charts/thinned_points.hpp"

namespace talus::ui {

namespace {

// The violation colour of the timeline and of the leg-length chart's stroke limits.
const QColor kViolationRed(0xc6, 0x28, 0x28);

}  // namespace

BoundedTraceChart::BoundedTraceChart(QWidget* parent) : QChartView(parent) {
    auto* chart = new QChart();
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->setAnimationOptions(QChart::NoAnimation);

    band_top_ = new QLineSeries(chart);
    band_bottom_ = new QLineSeries(chart);
    bands_ = new QAreaSeries(band_top_, band_bottom_);
    QColor band_fill = kViolationRed;
    band_fill.setAlpha(60);
    bands_->setBrush(band_fill);
    bands_->setPen(Qt::NoPen);
    chart->addSeries(bands_);

    trace_ = new QLineSeries(chart);
    trace_->setPen(QPen(QColor(0x1f, 0x77, 0xb4), 2));
    chart->addSeries(trace_);
    bound_line_ = new QLineSeries(chart);
    bound_line_->setPen(QPen(kViolationRed, 1.5, Qt::DashLine));
    chart->addSeries(bound_line_);

    time_axis_ = new QValueAxis(chart);
    value_axis_ = new QValueAxis(chart);
    chart->addAxis(time_axis_, Qt::AlignBottom);
    chart->addAxis(value_axis_, Qt::AlignLeft);
    for (QAbstractSeries* series : chart->series()) {
        series->attachAxis(time_axis_);
        series->attachAxis(value_axis_);
    }
    setChart(chart);
    setRenderHint(QPainter::Antialiasing, false);
    setMinimumHeight(180);
    setMinimumWidth(420);
    // Neither the bound nor the bands have an entry until there is one to show.
    chart->legend()->markers(bound_line_).first()->setVisible(false);
    chart->legend()->markers(bands_).first()->setVisible(false);
    rescale();
}

void BoundedTraceChart::set_names(const QString& trace, const QString& bound, const QString& over_bound,
                                  const QString& value_axis_title) {
    trace_->setName(trace);
    bound_line_->setName(bound);
    bands_->setName(over_bound);
    value_axis_->setTitleText(value_axis_title);
    time_axis_->setTitleText(tr("time (s)"));
    fit_legend(*chart(), legend_entries(), width());
}

void BoundedTraceChart::set_trace(std::span<const double> time_s, std::span<const double> values) {
    trace_->replace(thinned_points(time_s, values));
    peak_ = 0.0;
    for (const double value : values) {
        if (std::isfinite(value)) {
            peak_ = std::max(peak_, value);
        }
    }
    first_s_ = time_s.empty() ? 0.0 : time_s.front();
    last_s_ = time_s.empty() ? 1.0 : time_s.back();
    rescale();
}

void BoundedTraceChart::set_bound(std::optional<double> bound) {
    bound_ = bound;
    chart()->legend()->markers(bound_line_).first()->setVisible(bound.has_value());
    relayout_legend(*chart());
    fit_legend(*chart(), legend_entries(), width());
    rescale();
}

void BoundedTraceChart::set_over_bound_stretches(std::vector<std::pair<double, double>> stretches_s) {
    stretches_s_ = std::move(stretches_s);
    std::sort(stretches_s_.begin(), stretches_s_.end());
    chart()->legend()->markers(bands_).first()->setVisible(!stretches_s_.empty());
    relayout_legend(*chart());
    fit_legend(*chart(), legend_entries(), width());
    rescale();
}

void BoundedTraceChart::clear_trace() {
    trace_->clear();
    peak_ = 0.0;
    first_s_ = 0.0;
    last_s_ = 1.0;
    stretches_s_.clear();
    chart()->legend()->markers(bands_).first()->setVisible(false);
    rescale();
}

int BoundedTraceChart::trace_point_count() const {
    return static_cast<int>(trace_->count());
}

double BoundedTraceChart::value_axis_max() const {
    return value_axis_->max();
}

QString BoundedTraceChart::trace_name() const {
    return trace_->name();
}

QStringList BoundedTraceChart::legend_entries() const {
    QStringList entries{trace_->name()};
    if (bound_) {
        entries << bound_line_->name();
    }
    if (!stretches_s_.empty()) {
        entries << bands_->name();
    }
    return entries;
}

void BoundedTraceChart::resizeEvent(QResizeEvent* event) {
    fit_legend(*chart(), legend_entries(), event->size().width());
    QChartView::resizeEvent(event);
}

void BoundedTraceChart::rescale() {
    const double last_s = last_s_ > first_s_ ? last_s_ : first_s_ + 1.0;
    set_range_with_round_ticks(*time_axis_, first_s_, last_s);
    // From zero, so that the margin under the bound reads as a length; a tenth above the higher of the two.
    const double top = std::max({peak_, bound_.value_or(0.0), 1e-9}) * 1.1;
    set_range_with_round_ticks(*value_axis_, 0.0, top);
    const double from = time_axis_->min();
    const double to = time_axis_->max();
    if (bound_) {
        bound_line_->replace(QList<QPointF>{{from, *bound_}, {to, *bound_}});
    } else {
        bound_line_->clear();
    }
    // One area for every band: its top steps up to the axis' top inside each stretch, down to zero out of it.
    const double low = value_axis_->min();
    const double high = value_axis_->max();
    QList<QPointF> top_points{{from, low}};
    for (const auto& [start_s, end_s] : stretches_s_) {
        // A stretch one sample long still gets a band a hair wide, so that it shows.
        const double end = std::max(end_s, start_s + (to - from) * 1e-3);
        top_points << QPointF(start_s, low) << QPointF(start_s, high) << QPointF(end, high)
                   << QPointF(end, low);
    }
    top_points << QPointF(to, low);
    band_top_->replace(top_points);
    band_bottom_->replace(QList<QPointF>{{from, low}, {to, low}});
}

}  // namespace talus::ui
