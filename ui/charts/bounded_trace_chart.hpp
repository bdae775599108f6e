#pragma once
// One quantity along a session against the bound it must stay under: the trace, the bound as a dashed red
// line and the stretches where the plan breaks it as red bands, as the timeline marks every invalid
// stretch. The composer's actuator force margin (worst leg force against the rating) and the ankle's shift
// (against the profile's bound) are this chart; the owner names the series and the axes in its language.
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <QChartView>
#include <QString>

class QAreaSeries;
class QLineSeries;
class QValueAxis;

namespace talus::ui {

class BoundedTraceChart : public QChartView {
    Q_OBJECT
  public:
    explicit BoundedTraceChart(QWidget* parent = nullptr);

    /// The names in the current language: the trace, the bound, the bands over it, the value axis.
    void set_names(const QString& trace, const QString& bound, const QString& over_bound,
                   const QString& value_axis_title);
    /// `values` in the unit on screen, one per time; non-finite values are gaps. Long traces are thinned to
    /// what the plot can show, keeping every peak.
    void set_trace(std::span<const double> time_s, std::span<const double> values);
    /// None: nothing to compare with (the profile gives no bound); the line is hidden.
    void set_bound(std::optional<double> bound);
    /// The time spans (start, end) in which the plan breaks the bound, as validation found them.
    void set_over_bound_stretches(std::vector<std::pair<double, double>> stretches_s);
    void clear_trace();

    int trace_point_count() const;
    std::optional<double> bound() const { return bound_; }
    int over_bound_stretch_count() const { return static_cast<int>(stretches_s_.size()); }
    double value_axis_max() const;
    QString trace_name() const;

  protected:
    void resizeEvent(QResizeEvent* event) override;

  private:
    QStringList legend_entries() const;
    /// The value axis from zero to above both the trace's peak and the bound, then the bound line and the
    /// bands redrawn across the axes' ranges.
    void rescale();

    QLineSeries* trace_ = nullptr;
    QLineSeries* bound_line_ = nullptr;
    QLineSeries* band_top_ = nullptr;
    QLineSeries* band_bottom_ = nullptr;
    QAreaSeries* bands_ = nullptr;
    QValueAxis* time_axis_ = nullptr;
    QValueAxis* value_axis_ = nullptr;
    std::optional<double> bound_;
    double peak_ = 0.0;
    double first_s_ = 0.0;
    double last_s_ = 1.0;
    std::vector<std::pair<double, double>> stretches_s_;
};

}  // namespace talus::ui
