#pragma once
// The 3D view any screen embeds: the platform in a pose (commanded, and measured when a device reports
// one), camera presets, the reachable-envelope overlay and a status line that says whether the pose is
// reachable and why not. Without an X display it shows a placeholder that says so, and the status line
// still checks every pose.
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <QFutureWatcher>
#include <QImage>
#include <QWidget>

#include "talus/clinic/pose_verdict.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "view3d/camera_preset.hpp"
#include "view3d/platform_frame.hpp"

class QLabel;
class QPushButton;

namespace talus::ui {

class OffscreenVtkWidget;
class PlatformScene;

class PlatformView : public QWidget {
    Q_OBJECT
  public:
    explicit PlatformView(QWidget* parent = nullptr);
    ~PlatformView() override;

    void set_mechanism(const kinematics::Mechanism& mechanism);
    /// The foot on the platform: drawn with its big toe on the medial side, named in the picture, and the
    /// foot whose clinical words describe the platform's angles (right until told).
    void set_foot(kinematics::FootSide side);
    kinematics::FootSide foot() const { return foot_; }
    /// The pose the console asks for: the platform's angles (psi, theta, phi; foot_side.hpp), degrees.
    void set_commanded(const Eigen::Vector3d& angles_deg);
    /// The pose the device reports; while there is one, the solid platform shows it and the commanded
    /// pose is a ghost.
    void set_measured(const std::optional<Eigen::Vector3d>& angles_deg);
    /// The device's last report no longer says where the platform is (it stopped reporting): the solid
    /// platform is the commanded pose, and the status line gives the report as stale, not as measured.
    void set_measured_stale(const Eigen::Vector3d& last_reported_deg);
    /// Nothing the device reported says where the platform is now (nothing yet, or it moved since): the
    /// status line says the measured pose is unknown.
    void set_measured_unknown();
    /// The status line's text: the commanded pose, the verdict and what is known of the measured pose.
    QString status_text() const;
    /// The clinic's limits beyond the mechanism's (clinical and pain-free range, singularity margin): once
    /// set, "Reachable" means what plan validation would accept, and a pose beyond them says which and by how
    /// much. Without them (a hand-set pose on the 3D view screen) the verdict is the mechanism's alone.
    void set_pose_limits(const std::optional<clinic::PoseLimits>& limits);
    /// The device is halted, or was told to halt and never confirmed it (an emergency stop or a fault not
    /// yet acknowledged): `sentence`, the caller's whole words for it, comes first in the verdict, which is
    /// never shown as good. An empty text: it is not.
    void set_device_halted(const QString& sentence);
    void set_camera(CameraPreset preset);
    void set_envelope_visible(bool visible);
    /// The height of the ankle's axis above the foot plate (the patient's, else the profile's): the picture
    /// marks where the pose carries the axis and where it is at neutral (kinematics/ankle_axis_shift.hpp).
    /// Until it is set, the mechanism's (the profile's) is used.
    void set_ankle_axis_height(double height_m);
    double ankle_axis_height_m() const {
        return ankle_axis_height_m_.value_or(mechanism_.ankle_axis_height_m);
    }
    /// How far the commanded pose carries the ankle's axis from its neutral place, metres.
    double ankle_axis_shift_m() const;

    /// False when there is no X display and the placeholder is shown instead of the scene.
    bool renders_3d() const { return vtk_widget_ != nullptr; }
    /// Renders the scene now; a null image without a display.
    QImage render_frame();
    const PlatformFrame& commanded_frame() const { return commanded_; }
    /// The status line's text: "Reachable · leg 1 54 % ..." or why the pose cannot be reached.
    QString verdict() const;
    /// Whether the verdict is a good one: reachable, inside the limits set, the device not halted.
    bool verdict_good() const;
    bool envelope_ready() const { return envelope_ready_; }

  signals:
    /// After every pose change: whether the commanded pose is reachable, and the status line's text.
    void pose_checked(bool reachable, const QString& verdict);
    void envelope_computed();

  protected:
    void changeEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

  private:
    /// Sets every text of the view (controls, placeholder, verdict, the 3D picture's words) again.
    void retranslate();
    QWidget* build_controls();
    void show_foot();
    /// Shows the poses and their verdict, then reports the check (pose_checked).
    void refresh();
    /// Shows the poses and their verdict in the current language, and reports nothing.
    void show_poses();
    void start_envelope_sweep();
    QString legs_summary(const PlatformFrame& frame) const;
    /// The verdict, one reason a line (the status line joins them).
    QStringList verdict_lines() const;
    /// The clinic's limits the commanded pose breaks, one a line; empty when none are set or none broken.
    QStringList beyond_limits_lines() const;
    /// The verdict as the 3D picture says it: short when the pose is reachable (the status line below has
    /// every leg), each reason on its own lines when not, wrapped to the picture's width.
    QString picture_verdict() const;

    kinematics::Mechanism mechanism_;
    bool has_mechanism_ = false;
    std::optional<double> ankle_axis_height_m_;
    kinematics::FootSide foot_ = kinematics::FootSide::kRight;
    PlatformFrame commanded_;
    std::optional<PlatformFrame> measured_;
    std::optional<clinic::PoseLimits> limits_;
    QString device_halted_;
    /// What the status line says when there is no fresh measured pose (measured_ empty).
    enum class MeasuredNote { kNone, kStale, kUnknown };
    MeasuredNote measured_note_ = MeasuredNote::kNone;
    Eigen::Vector3d stale_deg_ = Eigen::Vector3d::Zero();
    OffscreenVtkWidget* vtk_widget_ = nullptr;
    std::unique_ptr<PlatformScene> scene_;
    QLabel* status_ = nullptr;
    QLabel* placeholder_ = nullptr;  // instead of the scene when there is no display
    QLabel* camera_label_ = nullptr;
    std::array<QPushButton*, 4> camera_buttons_{};  // front, side, top, free orbit
    QPushButton* envelope_button_ = nullptr;
    QFutureWatcher<std::vector<Eigen::Vector3d>> envelope_watcher_;
    bool envelope_ready_ = false;
    bool envelope_wanted_ = false;
    int mechanism_generation_ = 0;
    int envelope_generation_ = -1;
};

}  // namespace talus::ui
