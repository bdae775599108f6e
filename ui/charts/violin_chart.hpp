#pragma once
// Violin plots of the reachable psi, theta and phi (one per movement, drawn from the density of
// kinematics::AxisDistribution) with the clinical range of each drawn over it.
#include <array>
#include <optional>

#include <QChartView>

#include "talus/kinematics/axis_distribution.hpp"
#include "talus/kinematics/device_profile.hpp"

namespace talus::ui {

class ViolinChart : public QChartView {
    Q_OBJECT
  public:
    explicit ViolinChart(QWidget* parent = nullptr);

    /// Replaces what is drawn: axes in psi, theta, phi order, degrees.
    void show_distributions(const std::array<kinematics::AxisDistribution, 3>& axes,
                            const kinematics::RangeOfMotion& clinical_range);
    /// The outline of one violin as the chart holds it (right edge upwards, then left edge), for tests.
    int violin_point_count(int axis) const { return violin_points_[static_cast<std::size_t>(axis)]; }

  protected:
    void changeEvent(QEvent* event) override;

  private:
    /// The title, and what is drawn again with its names in the current language.
    void retranslate();
    void draw();

    struct Shown {
        std::array<kinematics::AxisDistribution, 3> axes;
        kinematics::RangeOfMotion clinical_range;
    };
    std::optional<Shown> shown_;
    std::array<int, 3> violin_points_{};
};

}  // namespace talus::ui
