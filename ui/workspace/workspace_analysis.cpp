#include "workspace/workspace_analysis.hpp"

#include <algorithm>

#include "talus/kinematics/mechanism.hpp"

namespace talus::ui {

WorkspaceAnalysis analyse_workspace(const kinematics::DeviceProfile& profile, int samples_per_axis,
                                    kinematics::FootSide side) {
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile);
    WorkspaceAnalysis analysis;
    analysis.profile_name = profile.name;
    analysis.side = side;
    analysis.clinical_range = profile.clinical_range();
    kinematics::WorkspaceOptions options;
    options.kind = kinematics::WorkspaceKind::kOrientation;
    options.samples = samples_per_axis;
    // At least two grid values per histogram bin: with more bins than that, some bins fall between grid
    // values and the violin shows notches that are the grid, not the device.
    options.histogram_bins = std::clamp((samples_per_axis - 1) / 4, 8, 30);
    // One core stays with the window: the sweep must not make the console stutter.
    options.threads = 1;
    analysis.workspace = kinematics::sweep_workspace(mechanism, options);
    const kinematics::Angles signs = kinematics::clinical_to_platform_signs(side);
    for (std::size_t axis = 0; axis < analysis.workspace.axes.size(); ++axis) {
        if (signs[static_cast<int>(axis)] < 0.0) {
            analysis.workspace.axes[axis] = kinematics::mirrored(analysis.workspace.axes[axis]);
        }
    }
    const kinematics::RangeOfMotion on_platform = kinematics::platform_range(analysis.clinical_range, side);
    analysis.coverage = kinematics::check_range_of_motion(mechanism, on_platform);
    analysis.margin = kinematics::singularity_margin(mechanism, on_platform);
    const kinematics::LoadCases cases = profile.effective_load_cases();
    analysis.requirements = kinematics::check_requirements(profile);
    analysis.support_grid_step_deg = analysis.requirements.options.range_grid_step_deg;
    analysis.support_load_n = cases.support_load_n;
    analysis.force_rating_n = profile.max_actuator_force_n;
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<kinematics::AxisSliceForce> slices = kinematics::support_leg_force_along_axis(
            mechanism, on_platform, cases, axis, analysis.support_grid_step_deg);
        for (kinematics::AxisSliceForce& slice : slices) {
            slice.angle_deg *= signs[axis];
            slice.worst.pose_deg = slice.worst.pose_deg.cwiseProduct(signs);
        }
        std::sort(slices.begin(), slices.end(),
                  [](const auto& a, const auto& b) { return a.angle_deg < b.angle_deg; });
        analysis.support_force_by_axis[static_cast<std::size_t>(axis)] = std::move(slices);
    }
    return analysis;
}

}  // namespace talus::ui
