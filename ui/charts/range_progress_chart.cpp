#include "charts/range_progress_chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QChart>
#include <QDateTime>
#include <QDateTimeAxis>
#include <QEvent>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QResizeEvent>
#include <QScatterSeries>
#include <QValueAxis>

#include "charts/legend_fit.hpp"
#include "charts/round_ticks.hpp"
#include "common/clinical_labels.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::ui {

namespace {

double msecs_of(const std::string& iso8601) {
    const QDateTime time = QDateTime::fromString(QString::fromStdString(iso8601), Qt::ISODate);
    return time.isValid() ? static_cast<double>(time.toMSecsSinceEpoch()) : 0.0;
}

const kinematics::AngleRange& range_on(const kinematics::RangeOfMotion& range, int axis) {
    return range.axis(axis);
}

// A run that never went sessions::kExercisedDeg into a direction did not exercise it: it gets no "reached"
// point there, rather than one at 0° that reads as a patient who could not move at all.
using sessions::kExercisedDeg;

}  // namespace

RangeProgressChart::RangeProgressChart(QWidget* parent) : QChartView(parent) {
    auto* chart = new QChart();
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->legend()->setAlignment(Qt::AlignBottom);  // or beside the plot when too narrow: fit_legend
    chart->setMargins(QMargins(4, 4, 4, 4));
    assessed_max_ = new QLineSeries(chart);
    assessed_min_ = new QLineSeries(chart);
    reached_max_ = new QScatterSeries(chart);
    reached_min_ = new QScatterSeries(chart);
    measured_on_device_ = new QScatterSeries(chart);
    // One hue per direction (blue: dorsiflexion, eversion, abduction; orange: their opposites), lines for
    // the assessed pain-free limit and dots for what runs reached; told apart in grey print too.
    const QColor positive(0x15, 0x65, 0xc0);
    const QColor negative(0xe6, 0x51, 0x00);
    assessed_max_->setPen(QPen(positive, 2));
    assessed_min_->setPen(QPen(negative, 2, Qt::DashLine));
    assessed_max_->setPointsVisible(true);
    assessed_min_->setPointsVisible(true);
    reached_max_->setColor(positive.lighter(130));
    reached_max_->setBorderColor(positive.darker(150));
    reached_min_->setColor(negative.lighter(130));
    reached_min_->setBorderColor(negative.darker(150));
    reached_min_->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
    reached_max_->setMarkerSize(9);
    reached_min_->setMarkerSize(9);
    // An assessment measured on the device (jogged to where the patient said stop) against one typed in
    // from a goniometer: a hollow triangle around the line's point, whichever direction it is.
    measured_on_device_->setMarkerShape(QScatterSeries::MarkerShapeTriangle);
    measured_on_device_->setMarkerSize(14);
    measured_on_device_->setColor(Qt::transparent);
    measured_on_device_->setBorderColor(QColor(0x2e, 0x7d, 0x32));
    measured_on_device_->setPen(QPen(QColor(0x2e, 0x7d, 0x32), 2));
    for (QAbstractSeries* series : std::initializer_list<QAbstractSeries*>{
             assessed_max_, assessed_min_, reached_max_, reached_min_, measured_on_device_}) {
        chart->addSeries(series);
    }
    time_axis_ = new QDateTimeAxis(chart);
    time_axis_->setFormat(QStringLiteral("yyyy-MM-dd"));
    time_axis_->setTickCount(3);  // more ticks than days would print the same date twice
    angle_axis_ = new QValueAxis(chart);
    chart->addAxis(time_axis_, Qt::AlignBottom);
    chart->addAxis(angle_axis_, Qt::AlignLeft);
    for (QAbstractSeries* series : chart->series()) {
        series->attachAxis(time_axis_);
        series->attachAxis(angle_axis_);
    }
    setChart(chart);
    setMinimumHeight(200);
    retranslate();
}

QStringList RangeProgressChart::legend_entries() const {
    QStringList entries{assessed_max_->name(), assessed_min_->name(), reached_max_->name(),
                        reached_min_->name()};
    if (measured_on_device_->count() > 0) {
        entries << measured_on_device_->name();
    }
    return entries;
}

void RangeProgressChart::resizeEvent(QResizeEvent* event) {
    fit_legend(*chart(), legend_entries(), event->size().width());
    QChartView::resizeEvent(event);
}

void RangeProgressChart::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QChartView::changeEvent(event);
}

void RangeProgressChart::retranslate() {
    time_axis_->setTitleText(tr("date"));
    redraw();
}

void RangeProgressChart::set_progress(const sessions::PatientProgress& progress) {
    progress_ = progress;
    redraw();
}

int RangeProgressChart::measured_on_device_point_count() const {
    return static_cast<int>(measured_on_device_->count());
}

int RangeProgressChart::reached_point_count() const {
    return static_cast<int>(reached_max_->count() + reached_min_->count());
}

void RangeProgressChart::set_axis(int axis) {
    axis_ = std::clamp(axis, 0, 2);
    redraw();
}

void RangeProgressChart::redraw() {
    const auto axis = static_cast<kinematics::Axis>(axis_);
    chart()->setTitle(tr("%1 over time").arg(movement_name(axis)));
    // Which way is up, briefly: a longer title is cut short on the axis of a small plot.
    angle_axis_->setTitleText(tr("degrees (+ %1)").arg(positive_movement(axis).toLower()));
    assessed_max_->setName(tr("pain-free %1").arg(positive_movement(axis).toLower()));
    assessed_min_->setName(tr("pain-free %1").arg(negative_movement(axis).toLower()));
    reached_max_->setName(tr("reached %1").arg(positive_movement(axis).toLower()));
    reached_min_->setName(tr("reached %1").arg(negative_movement(axis).toLower()));
    measured_on_device_->setName(tr("measured on the device"));
    QList<QPointF> assessed_max, assessed_min, reached_max, reached_min, on_device;
    double earliest = std::numeric_limits<double>::infinity();
    double latest = -earliest;
    double lowest = 0.0;
    double highest = 0.0;
    auto include = [&](double when, const kinematics::AngleRange& range) {
        earliest = std::min(earliest, when);
        latest = std::max(latest, when);
        lowest = std::min(lowest, range.min_deg);
        highest = std::max(highest, range.max_deg);
    };
    for (const sessions::RomAssessment& assessment : progress_.assessments) {
        const double when = msecs_of(assessment.assessed_at);
        const kinematics::AngleRange& range = range_on(assessment.pain_free, axis_);
        assessed_max.append({when, range.max_deg});
        assessed_min.append({when, range.min_deg});
        if (assessment.origin.source == sessions::AssessmentSource::kDevice) {
            on_device.append({when, range.max_deg});
            on_device.append({when, range.min_deg});
        }
        include(when, range);
    }
    for (const sessions::AchievedRange& run : progress_.runs) {
        const double when = msecs_of(run.started_at);
        const kinematics::AngleRange& range = range_on(run.range, axis_);
        if (range.max_deg >= kExercisedDeg) {
            reached_max.append({when, range.max_deg});
            include(when, {0.0, range.max_deg});
        }
        if (range.min_deg <= -kExercisedDeg) {
            reached_min.append({when, range.min_deg});
            include(when, {range.min_deg, 0.0});
        }
    }
    assessed_max_->replace(assessed_max);
    assessed_min_->replace(assessed_min);
    reached_max_->replace(reached_max);
    reached_min_->replace(reached_min);
    measured_on_device_->replace(on_device);
    // Named in the legend only for a patient who has such an assessment: most are measured by hand.
    for (QLegendMarker* marker : chart()->legend()->markers(measured_on_device_)) {
        marker->setVisible(!on_device.isEmpty());
    }
    if (!(latest >= earliest)) {
        const double now = static_cast<double>(QDateTime::currentMSecsSinceEpoch());
        earliest = now - 86'400'000.0;
        latest = now;
    }
    // A day either side, so that a single session still shows as a point inside the plot.
    time_axis_->setRange(QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(earliest - 86'400'000.0)),
                         QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(latest + 86'400'000.0)));
    set_range_with_round_ticks(*angle_axis_, std::floor(lowest / 5.0) * 5.0 - 5.0,
                               std::ceil(highest / 5.0) * 5.0 + 5.0);
    fit_legend(*chart(), legend_entries(), width());  // the names may have changed
}

}  // namespace talus::ui
