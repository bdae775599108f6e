#pragma once
// The worst leg force over the clinical range seen one axis at a time: for each movement, a line of the
// worst force any actuator needs with that movement held at each angle (the other two anywhere in their
// range), against the actuators' rating as a dashed red line. The Workspace screen shows it beside the
// violins; the owner names the movements and the axes in its language.
#include <array>
#include <optional>
#include <vector>

#include <QChartView>
#include <QPointF>
#include <QString>

class QLineSeries;
class QValueAxis;

namespace talus::ui {

class AxisForceChart : public QChartView {
    Q_OBJECT
  public:
    explicit AxisForceChart(QWidget* parent = nullptr);

    /// Per movement (psi, theta, phi order): (angle in degrees, worst force in newtons) points, ascending.
    void set_forces(const std::array<QList<QPointF>, 3>& angle_force);
    /// None: the profile gives no rating; the line is hidden.
    void set_rating(std::optional<double> rating_n);
    /// The names in the current language: each movement's line, the rating line, both axes, the title.
    void set_names(const std::array<QString, 3>& movements, const QString& rating, const QString& angle_axis,
                   const QString& force_axis, const QString& title);

    int point_count(int axis) const;
    double force_axis_max() const;

  protected:
    void resizeEvent(QResizeEvent* event) override;

  private:
    QStringList legend_entries() const;
    void rescale();

    std::array<QLineSeries*, 3> lines_{};
    QLineSeries* rating_line_ = nullptr;
    QValueAxis* angle_axis_ = nullptr;
    QValueAxis* force_axis_ = nullptr;
    std::optional<double> rating_n_;
    double peak_n_ = 0.0;
    double min_deg_ = -1.0;
    double max_deg_ = 1.0;
};

}  // namespace talus::ui
