#include "workspace/workspace_analysis.hpp"

#include <algorithm>

#include "talus/kinematics/mechanism.hpp"

namespace talus::ui {

WorkspaceAnalysis analyse_workspace(const kinematics::DeviceProfile& profile, int samples_per_axis) {
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile);
    WorkspaceAnalysis analysis;
    analysis.profile_name = profile.name;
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
    analysis.coverage = kinematics::check_range_of_motion(mechanism, analysis.clinical_range);
    analysis.margin = kinematics::singularity_margin(mechanism, analysis.clinical_range);
    return analysis;
}

}  // namespace talus::ui
