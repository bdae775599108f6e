#pragma once
// A patient's range over time for one movement: the pain-free range of each assessment (those measured on
// the device marked apart from those typed in) and the range each run reached (measured when the device
// reported it), both ends of each, against the date.
#include <QChartView>

#include "talus/sessions/patient_progress.hpp"
#include "talus/sessions/run_summary.hpp"

class QDateTimeAxis;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace talus::ui {

class RangeProgressChart : public QChartView {
    Q_OBJECT
  public:
    explicit RangeProgressChart(QWidget* parent = nullptr);

    void set_progress(const sessions::PatientProgress& progress);
    /// kinematics::Axis: which movement is plotted.
    void set_axis(int axis);
    int axis() const { return axis_; }
    int assessment_count() const { return static_cast<int>(progress_.assessments.size()); }
    int run_count() const { return static_cast<int>(progress_.runs.size()); }
    /// The "reached" points drawn for the movement shown: one per direction a run went into (a run that
    /// never moved into a direction has none there).
    int reached_point_count() const;
    /// Both ends of each assessment of the source device (AssessmentSource), on the movement shown.
    int measured_on_device_point_count() const;

  protected:
    void changeEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

  private:
    /// The names the legend shows (fit_legend).
    QStringList legend_entries() const;
    /// The axis titles, and the title and series' names (they name the movement) in the current language.
    void retranslate();
    void redraw();

    sessions::PatientProgress progress_;
    int axis_ = 1;
    QLineSeries* assessed_max_;
    QLineSeries* assessed_min_;
    QScatterSeries* reached_max_;
    QScatterSeries* reached_min_;
    QScatterSeries* measured_on_device_;
    QDateTimeAxis* time_axis_;
    QValueAxis* angle_axis_;
};

}  // namespace talus::ui
