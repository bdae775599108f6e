#pragma once
// The 3D view screen: the platform in 3D, a plan's trajectory played back, and the pose set by hand with
// one control per movement when nothing plays.
#include <array>
#include <vector>

#include <QWidget>

#include "common/wording.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "view3d/timed_pose.hpp"

class QDoubleSpinBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QPushButton;

namespace talus::ui {

class PlatformView;
class PlaybackBar;
class PosePlayback;

class ViewScreen : public QWidget {
    Q_OBJECT
  public:
    explicit ViewScreen(QWidget* parent = nullptr);

    void set_mechanism(const kinematics::Mechanism& mechanism);
    /// The foot on the platform: plans opened here are mirrored for it, the hand controls are its clinical
    /// angles and the view draws it.
    void set_foot(kinematics::FootSide side);
    /// A trajectory to play back, with the name the screen shows for it; throws std::invalid_argument for
    /// samples PosePlayback refuses (nothing shown changes then).
    void set_trajectory(std::vector<TimedPose> samples, const QString& title);

    /// Loads a plan file and plays its trajectory; false (with the reason on screen) when it cannot.
    bool open_plan_file(const QString& path);
    /// Shows, in red above the view, why something cannot be played back.
    void show_title_problem(Wording wording);

    PlatformView* view() const { return view_; }
    QLabel* title() const { return title_; }
    PosePlayback* playback() const { return playback_; }
    PlaybackBar* playback_bar() const { return bar_; }
    /// The hand controls, the foot's clinical angles in abduction, dorsiflexion, eversion order.
    QDoubleSpinBox* angle_box(int axis) const { return angle_boxes_[static_cast<std::size_t>(axis)]; }

  protected:
    void changeEvent(QEvent* event) override;

  private:
    /// Sets every text of the screen in the current language.
    void retranslate();
    QWidget* build_pose_controls();
    void show_pose(const Eigen::Vector3d& angles_deg);
    void set_pose_by_hand();

    PlatformView* view_;
    PosePlayback* playback_;
    PlaybackBar* bar_;
    QLabel* title_;
    WordedLabel title_words_;
    QPushButton* open_;
    QGroupBox* pose_group_;
    QFormLayout* pose_form_;
    QPushButton* neutral_;
    QLabel* hint_;
    std::array<QDoubleSpinBox*, 3> angle_boxes_{};
    kinematics::Mechanism mechanism_;
    kinematics::FootSide foot_ = kinematics::FootSide::kRight;
    bool showing_playback_ = false;
};

}  // namespace talus::ui
