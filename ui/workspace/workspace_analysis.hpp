#pragma once
// Everything the workspace screen shows about one device profile, computed in one call off the UI thread:
// the orientational workspace sweep, whether the clinical range is covered, the singularity margin, the
// support load's worst leg force along each axis of the clinical range, and the paper's requirements, for
// one foot: the clinical range mirrored onto the platform for it, and the platform's axes seen as that foot's
// movements (kinematics/foot_side.hpp).
#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/foot_side.hpp"
#include "talus/kinematics/load_case_forces.hpp"
#include "talus/kinematics/range_of_motion_check.hpp"
#include "talus/kinematics/requirements_check.hpp"
#include "talus/kinematics/singularities.hpp"
#include "talus/kinematics/workspace.hpp"

namespace talus::ui {

struct WorkspaceAnalysis {
    std::string profile_name;
    kinematics::FootSide side = kinematics::FootSide::kRight;
    kinematics::RangeOfMotion clinical_range;  // the foot's
    /// The sweep; its axes' distributions are the foot's clinical angles (mirrored where the platform's
    /// angle is the movement's negative).
    kinematics::WorkspaceResult workspace;
    /// Poses in these two are the platform's; clinical_angles(pose, side) gives the foot's.
    kinematics::RangeOfMotionReport coverage;
    kinematics::SingularityMargin margin;
    /// Per axis (psi, theta, phi), the support load's worst leg force with that axis held at each value of
    /// the range (kinematics::support_leg_force_along_axis on the platform's range for this foot), the
    /// angles given back as the foot's clinical ones, ascending.
    std::array<std::vector<kinematics::AxisSliceForce>, 3> support_force_by_axis;
    double support_grid_step_deg = 1.0;
    double support_load_n = 0.0;
    std::optional<double> force_rating_n;
    /// The paper's requirements row by row, as talus-cli requirements judges them (both feet).
    kinematics::RequirementsReport requirements;
};

/// `samples_per_axis` of the paper's [-90, 90] degree grid (150 reproduces the paper's figures).
WorkspaceAnalysis analyse_workspace(const kinematics::DeviceProfile& profile, int samples_per_axis,
                                    kinematics::FootSide side);

}  // namespace talus::ui
