#include "charts/outcome_progress_chart.hpp"

#include <algorithm>
#include <limits>

#include <QChart>
#include <QDateTime>
#include <QDateTimeAxis>
#include <QEvent>
#include <QLineSeries>
#include <QResizeEvent>
#include <QScatterSeries>
#include <QValueAxis>

#include "charts/legend_fit.hpp"
#include "talus/sessions/cait.hpp"

namespace talus::ui {

namespace {

double msecs_of(const std::string& iso8601) {
    const QDateTime time = QDateTime::fromString(QString::fromStdString(iso8601), Qt::ISODate);
    return time.isValid() ? static_cast<double>(time.toMSecsSinceEpoch()) : 0.0;
}

constexpr double kDayMs = 24.0 * 3600.0 * 1000.0;

}  // namespace

OutcomeProgressChart::OutcomeProgressChart(QWidget* parent) : QChartView(parent) {
    setObjectName(QStringLiteral("outcomeProgressChart"));
    auto* chart = new QChart();
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->setMargins(QMargins(4, 4, 4, 4));
    pain_before_ = new QScatterSeries(chart);
    pain_after_ = new QScatterSeries(chart);
    pain_before_->setColor(QColor(0xef, 0x6c, 0x00));
    pain_after_->setColor(QColor(0xc6, 0x28, 0x28));
    pain_before_->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
    pain_before_->setMarkerSize(9);
    pain_after_->setMarkerSize(9);
    // The Pain button's ratings during each run; those that reached the patient's stop rule (and so
    // stopped the session) as stars, so that a pain stop stands out from a pain noted.
    pain_pressed_ = new QScatterSeries(chart);
    pain_pressed_->setMarkerShape(QScatterSeries::MarkerShapeTriangle);
    pain_pressed_->setColor(QColor(0xad, 0x14, 0x57));
    pain_pressed_->setMarkerSize(10);
    pain_stops_ = new QScatterSeries(chart);
    pain_stops_->setMarkerShape(QScatterSeries::MarkerShapeStar);
    pain_stops_->setColor(QColor(0xb7, 0x1c, 0x1c));
    pain_stops_->setMarkerSize(16);
    cait_left_ = new QLineSeries(chart);
    cait_right_ = new QLineSeries(chart);
    cait_left_->setPen(QPen(QColor(0x6a, 0x1b, 0x9a), 2));
    cait_right_->setPen(QPen(QColor(0x15, 0x65, 0xc0), 2));
    cait_left_->setPointsVisible(true);
    cait_right_->setPointsVisible(true);
    cait_cutoff_ = new QLineSeries(chart);
    cait_cutoff_->setPen(QPen(Qt::gray, 1, Qt::DashLine));
    for (QAbstractSeries* series : std::initializer_list<QAbstractSeries*>{
             pain_before_, pain_after_, pain_pressed_, pain_stops_, cait_left_, cait_right_, cait_cutoff_}) {
        chart->addSeries(series);
    }
    time_axis_ = new QDateTimeAxis(chart);
    time_axis_->setFormat(QStringLiteral("yyyy-MM-dd"));
    time_axis_->setTickCount(3);
    pain_axis_ = new QValueAxis(chart);
    pain_axis_->setRange(sessions::kPainRatingMin, sessions::kPainRatingMax);
    pain_axis_->setTickCount(6);
    pain_axis_->setLabelFormat(QStringLiteral("%d"));
    cait_axis_ = new QValueAxis(chart);
    cait_axis_->setRange(0, sessions::kCaitMaxScore);
    cait_axis_->setTickCount(7);
    cait_axis_->setLabelFormat(QStringLiteral("%d"));
    chart->addAxis(time_axis_, Qt::AlignBottom);
    chart->addAxis(pain_axis_, Qt::AlignLeft);
    chart->addAxis(cait_axis_, Qt::AlignRight);
    for (QAbstractSeries* series :
         std::initializer_list<QAbstractSeries*>{pain_before_, pain_after_, pain_pressed_, pain_stops_}) {
        series->attachAxis(time_axis_);
        series->attachAxis(pain_axis_);
    }
    for (QAbstractSeries* series :
         std::initializer_list<QAbstractSeries*>{cait_left_, cait_right_, cait_cutoff_}) {
        series->attachAxis(time_axis_);
        series->attachAxis(cait_axis_);
    }
    setChart(chart);
    setMinimumHeight(220);
    setMinimumWidth(200);  // beside the CAIT form, it must not widen the Patients screen
    setRenderHint(QPainter::Antialiasing);
    retranslate();
    set_progress({});
}

void OutcomeProgressChart::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QChartView::changeEvent(event);
}

void OutcomeProgressChart::retranslate() {
    chart()->setTitle(tr("Pain and CAIT over time"));
    time_axis_->setTitleText(tr("date"));
    pain_axis_->setTitleText(tr("pain (0-10)"));
    cait_axis_->setTitleText(tr("CAIT (0-30)"));
    pain_before_->setName(tr("pain before the run"));
    pain_after_->setName(tr("pain after the run"));
    pain_pressed_->setName(tr("Pain button during the run"));
    pain_stops_->setName(tr("pain stop (reached the stop rule)"));
    cait_left_->setName(tr("CAIT, left ankle"));
    cait_right_->setName(tr("CAIT, right ankle"));
    cait_cutoff_->setName(tr("CAIT %1: instability suggested").arg(sessions::kCaitInstabilityAtMost));
    fit_legend(*chart(), legend_entries(), width());
}

QStringList OutcomeProgressChart::legend_entries() const {
    return {pain_before_->name(), pain_after_->name(), pain_pressed_->name(), pain_stops_->name(),
            cait_left_->name(),   cait_right_->name(), cait_cutoff_->name()};
}

void OutcomeProgressChart::resizeEvent(QResizeEvent* event) {
    fit_legend(*chart(), legend_entries(), event->size().width());
    QChartView::resizeEvent(event);
}

void OutcomeProgressChart::set_progress(const sessions::PatientProgress& progress) {
    for (QXYSeries* series : std::initializer_list<QXYSeries*>{
             pain_before_, pain_after_, pain_pressed_, pain_stops_, cait_left_, cait_right_, cait_cutoff_}) {
        series->clear();
    }
    double first_ms = std::numeric_limits<double>::max();
    double last_ms = std::numeric_limits<double>::lowest();
    const auto include = [&](double ms) {
        first_ms = std::min(first_ms, ms);
        last_ms = std::max(last_ms, ms);
    };
    for (std::size_t i = 0; i < progress.runs.size() && i < progress.pain.size(); ++i) {
        const double ms = msecs_of(progress.runs[i].started_at);
        const sessions::PainRatings& ratings = progress.pain[i].ratings;
        if (ratings.before) {
            pain_before_->append(ms, *ratings.before);
            include(ms);
        }
        if (ratings.after) {
            pain_after_->append(ms, *ratings.after);
            include(ms);
        }
        for (const sessions::PainEvent& event : progress.pain[i].events) {
            if (event.rating) {
                const bool stop = sessions::pain_reaches_stop_rule(*event.rating, progress.pain_stop_rule);
                (stop ? pain_stops_ : pain_pressed_)->append(ms, *event.rating);
                include(ms);
            }
        }
    }
    for (const sessions::CaitRecord& record : progress.cait) {
        const double ms = msecs_of(record.assessed_at);
        (record.side == sessions::Side::kLeft ? cait_left_ : cait_right_)->append(ms, record.score);
        include(ms);
    }
    if (first_ms > last_ms) {  // nothing yet: today
        first_ms = last_ms = static_cast<double>(QDateTime::currentMSecsSinceEpoch());
    }
    // A day either side, so that a single point is not on the frame.
    first_ms -= kDayMs;
    last_ms += kDayMs;
    cait_cutoff_->append(first_ms, sessions::kCaitInstabilityAtMost);
    cait_cutoff_->append(last_ms, sessions::kCaitInstabilityAtMost);
    time_axis_->setRange(QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(first_ms)),
                         QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(last_ms)));
}

int OutcomeProgressChart::pain_before_points() const {
    return static_cast<int>(pain_before_->count());
}

int OutcomeProgressChart::pain_after_points() const {
    return static_cast<int>(pain_after_->count());
}

int OutcomeProgressChart::pain_press_points() const {
    return static_cast<int>(pain_pressed_->count());
}

int OutcomeProgressChart::pain_stop_points() const {
    return static_cast<int>(pain_stops_->count());
}

int OutcomeProgressChart::cait_points() const {
    return static_cast<int>(cait_left_->count() + cait_right_->count());
}

}  // namespace talus::ui
