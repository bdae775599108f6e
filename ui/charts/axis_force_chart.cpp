#include "charts/axis_force_chart.hpp"

#include <algorithm>

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QResizeEvent>
#include <QValueAxis>

#include "charts/legend_fit.hpp"
#include "charts/round_ticks.hpp"

namespace talus::ui {

namespace {

// The movements' colours of the leg-length chart's legs would say "leg 2" here: others, one per movement.
const std::array<QColor, 3> kMovementColours{QColor(0xe6, 0x7e, 0x22), QColor(0x1f, 0x77, 0xb4),
                                             QColor(0x2c, 0xa0, 0x2c)};
const QColor kViolationRed(0xc6, 0x28, 0x28);

}  // namespace

AxisForceChart::AxisForceChart(QWidget* parent) : QChartView(parent) {
    auto* chart = new QChart();
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->setAnimationOptions(QChart::NoAnimation);
    for (std::size_t axis = 0; axis < lines_.size(); ++axis) {
        lines_[axis] = new QLineSeries(chart);
        lines_[axis]->setPen(QPen(kMovementColours[axis], 2));
        chart->addSeries(lines_[axis]);
    }
    rating_line_ = new QLineSeries(chart);
    rating_line_->setPen(QPen(kViolationRed, 1.5, Qt::DashLine));
    chart->addSeries(rating_line_);
    angle_axis_ = new QValueAxis(chart);
    force_axis_ = new QValueAxis(chart);
    chart->addAxis(angle_axis_, Qt::AlignBottom);
    chart->addAxis(force_axis_, Qt::AlignLeft);
    for (QAbstractSeries* series : chart->series()) {
        series->attachAxis(angle_axis_);
        series->attachAxis(force_axis_);
    }
    setChart(chart);
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(300, 260);
    chart->legend()->markers(rating_line_).first()->setVisible(false);  // until there is a rating
    rescale();
}

void AxisForceChart::set_forces(const std::array<QList<QPointF>, 3>& angle_force) {
    peak_n_ = 0.0;
    min_deg_ = 0.0;
    max_deg_ = 0.0;
    for (std::size_t axis = 0; axis < lines_.size(); ++axis) {
        lines_[axis]->replace(angle_force[axis]);
        for (const QPointF& point : angle_force[axis]) {
            peak_n_ = std::max(peak_n_, point.y());
            min_deg_ = std::min(min_deg_, point.x());
            max_deg_ = std::max(max_deg_, point.x());
        }
    }
    rescale();
}

void AxisForceChart::set_rating(std::optional<double> rating_n) {
    rating_n_ = rating_n;
    chart()->legend()->markers(rating_line_).first()->setVisible(rating_n.has_value());
    relayout_legend(*chart());
    fit_legend(*chart(), legend_entries(), width());
    rescale();
}

void AxisForceChart::set_names(const std::array<QString, 3>& movements, const QString& rating,
                               const QString& angle_axis, const QString& force_axis, const QString& title) {
    for (std::size_t axis = 0; axis < lines_.size(); ++axis) {
        lines_[axis]->setName(movements[axis]);
    }
    rating_line_->setName(rating);
    angle_axis_->setTitleText(angle_axis);
    force_axis_->setTitleText(force_axis);
    chart()->setTitle(title);
    fit_legend(*chart(), legend_entries(), width());
}

int AxisForceChart::point_count(int axis) const {
    return static_cast<int>(lines_[static_cast<std::size_t>(axis)]->count());
}

double AxisForceChart::force_axis_max() const {
    return force_axis_->max();
}

QStringList AxisForceChart::legend_entries() const {
    QStringList entries;
    for (const QLineSeries* line : lines_) {
        entries << line->name();
    }
    if (rating_n_) {
        entries << rating_line_->name();
    }
    return entries;
}

void AxisForceChart::resizeEvent(QResizeEvent* event) {
    fit_legend(*chart(), legend_entries(), event->size().width());
    QChartView::resizeEvent(event);
}

void AxisForceChart::rescale() {
    const double to = max_deg_ > min_deg_ ? max_deg_ : min_deg_ + 1.0;
    set_range_with_round_ticks(*angle_axis_, min_deg_, to);
    const double top = std::max({peak_n_, rating_n_.value_or(0.0), 1.0}) * 1.1;
    set_range_with_round_ticks(*force_axis_, 0.0, top);
    if (rating_n_) {
        rating_line_->replace(
            QList<QPointF>{{angle_axis_->min(), *rating_n_}, {angle_axis_->max(), *rating_n_}});
    } else {
        rating_line_->clear();
    }
}

}  // namespace talus::ui
