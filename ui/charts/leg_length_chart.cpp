#include "charts/leg_length_chart.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <QChart>
#include <QEvent>
#include <QLegend>
#include <QLegendMarker>
#include <QPen>
#include <QResizeEvent>

#include "charts/legend_fit.hpp"
#include "charts/round_ticks.hpp"
#include "charts/thinned_points.hpp"

namespace talus::ui {

namespace {

const std::array<QColor, 3> kLegColours{QColor(0x1f, 0x77, 0xb4), QColor(0x2c, 0xa0, 0x2c),
                                        QColor(0x94, 0x67, 0xbd)};

double millimetres(double metres) {
    return metres * 1000.0;
}

QLineSeries* make_series(QChart* chart, const QPen& pen) {
    auto* series = new QLineSeries(chart);
    series->setPen(pen);
    series->setUseOpenGL(false);
    chart->addSeries(series);
    return series;
}

}  // namespace

LegLengthChart::LegLengthChart(QWidget* parent) : QChartView(parent) {
    auto* chart = new QChart();
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->setAnimationOptions(QChart::NoAnimation);
    for (int leg = 0; leg < 3; ++leg) {
        commanded_[leg] = make_series(chart, QPen(kLegColours[leg], 2));
    }
    for (int leg = 0; leg < 3; ++leg) {
        QPen pen(kLegColours[leg].darker(160), 1.5, Qt::DotLine);
        measured_[leg] = make_series(chart, pen);
    }
    const QPen limit_pen(QColor(0xc6, 0x28, 0x28), 1.5, Qt::DashLine);
    stroke_min_line_ = make_series(chart, limit_pen);
    stroke_max_line_ = make_series(chart, limit_pen);

    time_axis_ = new QValueAxis(chart);
    length_axis_ = new QValueAxis(chart);
    chart->addAxis(time_axis_, Qt::AlignBottom);
    chart->addAxis(length_axis_, Qt::AlignLeft);
    for (QAbstractSeries* series : chart->series()) {
        series->attachAxis(time_axis_);
        series->attachAxis(length_axis_);
    }
    // The second limit line shares the first one's legend entry.
    chart->legend()->markers(stroke_max_line_).first()->setVisible(false);
    for (QLineSeries* series : measured_) {
        chart->legend()->markers(series).first()->setVisible(false);
    }
    setChart(chart);
    setRenderHint(QPainter::Antialiasing, false);
    setMinimumHeight(180);
    setMinimumWidth(420);  // beside a 3D view a splitter would squeeze the plot to a sliver
    update_time_axis(0.0, 1.0);
    retranslate();
}

QStringList LegLengthChart::legend_entries() const {
    QStringList entries;
    for (const QLineSeries* series : commanded_) {
        entries << series->name();
    }
    if (measured_shown_) {
        entries << measured_[0]->name();  // one entry for the three measured traces
    }
    entries << stroke_min_line_->name();  // and one for both limit lines
    return entries;
}

void LegLengthChart::resizeEvent(QResizeEvent* event) {
    fit_legend(*chart(), legend_entries(), event->size().width());
    QChartView::resizeEvent(event);
}

void LegLengthChart::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QChartView::changeEvent(event);
}

void LegLengthChart::retranslate() {
    for (int leg = 0; leg < 3; ++leg) {
        commanded_[leg]->setName(tr("leg %1").arg(leg + 1));
        measured_[leg]->setName(tr("measured (dotted)"));
    }
    stroke_min_line_->setName(tr("stroke limits"));  // the second limit line has no legend entry of its own
    time_axis_->setTitleText(tr("time (s)"));
    length_axis_->setTitleText(tr("length (mm)"));
    fit_legend(*chart(), legend_entries(), width());
}

void LegLengthChart::set_stroke_limits(double stroke_min_m, double stroke_max_m) {
    stroke_min_mm_ = millimetres(stroke_min_m);
    stroke_max_mm_ = millimetres(stroke_max_m);
    const double margin = std::max(1.0, 0.08 * (stroke_max_mm_ - stroke_min_mm_));
    set_range_with_round_ticks(*length_axis_, stroke_min_mm_ - margin, stroke_max_mm_ + margin);
    draw_limit_lines();
}

void LegLengthChart::set_trace(std::array<QLineSeries*, 3>& series, std::span<const double> time_s,
                               std::span<const kinematics::LegLengths> lengths_m) {
    std::vector<double> leg_mm(lengths_m.size());
    for (int leg = 0; leg < 3; ++leg) {
        std::transform(lengths_m.begin(), lengths_m.end(), leg_mm.begin(),
                       [leg](const kinematics::LegLengths& lengths) { return millimetres(lengths[leg]); });
        series[leg]->replace(thinned_points(time_s, leg_mm));
    }
    if (!time_s.empty()) {
        update_time_axis(time_s.front(), time_s.back());
    }
}

void LegLengthChart::set_commanded(std::span<const double> time_s,
                                   std::span<const kinematics::LegLengths> lengths_m) {
    set_trace(commanded_, time_s, lengths_m);
}

void LegLengthChart::set_measured(std::span<const double> time_s,
                                  std::span<const kinematics::LegLengths> lengths_m) {
    set_trace(measured_, time_s, lengths_m);
    measured_shown_ = !time_s.empty();
    for (QLineSeries* series : measured_) {
        chart()->legend()->markers(series).first()->setVisible(measured_shown_ && series == measured_[0]);
    }
    fit_legend(*chart(), legend_entries(), width());
}

void LegLengthChart::append_live(double time_s, const kinematics::LegLengths& commanded_m,
                                 const std::optional<kinematics::LegLengths>& measured_m) {
    const double oldest_kept_s = time_s - live_window_s_;
    auto append_and_trim = [oldest_kept_s, time_s](QLineSeries* series, double length_m) {
        series->append(time_s, millimetres(length_m));
        int stale = 0;
        while (stale < series->count() && series->at(stale).x() < oldest_kept_s) {
            ++stale;
        }
        if (stale > 0) {
            series->removePoints(0, stale);
        }
    };
    for (int leg = 0; leg < 3; ++leg) {
        append_and_trim(commanded_[leg], commanded_m[leg]);
        if (measured_m) {
            append_and_trim(measured_[leg], (*measured_m)[leg]);
        }
    }
    if (measured_m && !measured_shown_) {
        measured_shown_ = true;
        chart()->legend()->markers(measured_[0]).first()->setVisible(true);
        fit_legend(*chart(), legend_entries(), width());
    }
    update_time_axis(std::max(0.0, oldest_kept_s), std::max(time_s, live_window_s_));
}

void LegLengthChart::clear_traces() {
    for (QLineSeries* series : commanded_) {
        series->clear();
    }
    for (QLineSeries* series : measured_) {
        series->clear();
    }
    update_time_axis(0.0, 1.0);
}

void LegLengthChart::update_time_axis(double first_s, double last_s) {
    if (!(last_s > first_s)) {
        last_s = first_s + 1.0;
    }
    // Anchored at zero, the ticks of a scrolling live plot stay on whole seconds.
    set_range_with_round_ticks(*time_axis_, first_s, last_s);
    draw_limit_lines();
}

void LegLengthChart::draw_limit_lines() {
    const double from = time_axis_->min();
    const double to = time_axis_->max();
    stroke_min_line_->replace(QList<QPointF>{{from, stroke_min_mm_}, {to, stroke_min_mm_}});
    stroke_max_line_->replace(QList<QPointF>{{from, stroke_max_mm_}, {to, stroke_max_mm_}});
}

}  // namespace talus::ui
