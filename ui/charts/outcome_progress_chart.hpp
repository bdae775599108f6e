#pragma once
// A patient's pain and outcomes over time: the pain before and after each run and the ratings of the Pain
// button during it, those that reached the stop rule apart (NRS 0-10, left axis), and the
// CAIT score of each questionnaire (0-30, right axis, one line per ankle), against the date, with the CAIT
// cut-off (25 or less suggests functional instability; sessions/cait.hpp says whose) as a dashed line.
#include <QChartView>

#include "talus/sessions/patient_progress.hpp"

class QDateTimeAxis;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace talus::ui {

class OutcomeProgressChart : public QChartView {
    Q_OBJECT
  public:
    explicit OutcomeProgressChart(QWidget* parent = nullptr);

    void set_progress(const sessions::PatientProgress& progress);
    int pain_before_points() const;
    int pain_after_points() const;
    /// Rated Pain button presses below the stop rule, and those that reached it.
    int pain_press_points() const;
    int pain_stop_points() const;
    /// Both ankles' questionnaires.
    int cait_points() const;

  protected:
    void changeEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

  private:
    void retranslate();
    /// The names the legend shows (fit_legend).
    QStringList legend_entries() const;

    QScatterSeries* pain_before_;
    QScatterSeries* pain_after_;
    QScatterSeries* pain_pressed_;
    QScatterSeries* pain_stops_;
    QLineSeries* cait_left_;
    QLineSeries* cait_right_;
    QLineSeries* cait_cutoff_;
    QDateTimeAxis* time_axis_;
    QValueAxis* pain_axis_;
    QValueAxis* cait_axis_;
};

}  // namespace talus::ui
