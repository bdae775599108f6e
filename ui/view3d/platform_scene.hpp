#pragma once
// The whole 3D scene of the platform, assembled in one place: base, central strut and pivot, the three
// actuators as housing and rod, their joints, the platform with a foot on it, an optional ghost of a second
// pose, the ankle's axis against its neutral place, the reachable envelope and the verdict text. Knows VTK;
// knows nothing of Qt.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "talus/kinematics/foot_side.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "view3d/camera_preset.hpp"
#include "view3d/platform_frame.hpp"

class vtkRenderer;

namespace talus::ui {

class PlatformScene {
  public:
    explicit PlatformScene(vtkRenderer* renderer);
    ~PlatformScene();
    PlatformScene(const PlatformScene&) = delete;
    PlatformScene& operator=(const PlatformScene&) = delete;

    /// Sizes every part after the device's geometry; call before the first frame and on a profile change.
    void set_mechanism(const kinematics::Mechanism& mechanism);
    /// The solid platform and legs. `verdict` is drawn in the corner (red when the pose is invalid).
    /// `verdict_good`: the verdict is drawn in green, otherwise in red (the platform is red when it cannot
    /// reach the pose).
    void show_pose(const PlatformFrame& frame, const std::string& verdict, bool verdict_good);
    /// The ankle's axis where the pose carries it and where it is at neutral (base frame, metres), joined by
    /// a line, with `label` (the shift in words) beside it.
    void show_ankle_axis(const Eigen::Vector3d& neutral_m, const Eigen::Vector3d& displaced_m,
                         const std::string& label);
    /// A translucent second platform (the commanded pose while the solid one shows the measured one).
    void show_ghost(const std::optional<PlatformFrame>& frame);
    /// Points the toe of the foot reaches over the profile's reachable orientations, metres.
    void set_envelope(const std::vector<Eigen::Vector3d>& toe_points_m);
    void set_envelope_visible(bool visible);
    void apply_camera(CameraPreset preset);
    /// Which foot stands on the platform: its big toe is drawn on the medial side (the patient's left for a
    /// right foot, -y; kinematics/foot_side.hpp), and the words name the foot and its two sides beside it.
    void set_foot(kinematics::FootSide side, const std::string& foot_name, const std::string& medial,
                  const std::string& lateral);

    /// Where the toe of the foot is, on the platform's frame (forward is +x), for the envelope.
    Eigen::Vector3d toe_on_platform_m() const;

  private:
    struct Parts;
    std::unique_ptr<Parts> parts_;
};

}  // namespace talus::ui
