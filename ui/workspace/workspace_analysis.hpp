#pragma once
// Everything the workspace screen shows about one device profile, computed in one call off the UI thread:
// the orientational workspace sweep, whether the clinical range is covered, and the singularity margin.
#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/range_of_motion_check.hpp"
#include "talus/kinematics/singularities.hpp"
#include "talus/kinematics/workspace.hpp"

namespace talus::ui {

struct WorkspaceAnalysis {
    std::string profile_name;
    kinematics::RangeOfMotion clinical_range;
    kinematics::WorkspaceResult workspace;
    kinematics::RangeOfMotionReport coverage;
    kinematics::SingularityMargin margin;
};

/// `samples_per_axis` of the paper's [-90, 90] degree grid (150 reproduces the paper's figures).
WorkspaceAnalysis analyse_workspace(const kinematics::DeviceProfile& profile, int samples_per_axis);

}  // namespace talus::ui
