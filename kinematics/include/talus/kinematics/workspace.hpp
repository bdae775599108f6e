#pragma once
// The paper's workspace sweeps (section IV.B.2): a regular grid of N samples per axis, end points included
// (as MATLAB's linspace, which is what reproduces the paper's figures), every grid pose checked with
// is_pose_reachable, on all cores.
//   orientation: position at the pivot; psi, theta, phi each in [-90, 90] degrees
//   position:    orientation zero; x, y in [-0.5, 0.5] m, z in [0, 1] m
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "talus/kinematics/axis_distribution.hpp"
#include "talus/kinematics/mechanism.hpp"

namespace talus::kinematics {

enum class WorkspaceKind { kOrientation, kPosition };

struct AxisGrid {
    double lo = 0.0;
    double hi = 0.0;
    double at(int index, int samples) const {
        return samples == 1 ? lo : lo + (hi - lo) * index / (samples - 1);
    }
};

struct WorkspaceOptions {
    WorkspaceKind kind = WorkspaceKind::kOrientation;
    int samples = 150;         // per axis, >= 2
    bool keep_points = false;  // fill WorkspaceResult::points
    int threads = 0;           // 0: every hardware thread
    int histogram_bins = 30;
    /// The grid per axis (degrees or metres); when unset, the paper's ranges for the kind.
    std::optional<std::array<AxisGrid, 3>> grid;

    static std::array<AxisGrid, 3> default_grid(WorkspaceKind kind);
};

struct WorkspaceResult {
    WorkspaceKind kind = WorkspaceKind::kOrientation;
    int samples = 0;
    std::int64_t evaluated = 0;
    std::int64_t reachable = 0;
    /// psi, theta, phi in degrees, or x, y, z in metres.
    std::array<AxisDistribution, 3> axes;
    std::vector<Eigen::Vector3d> points;  // reachable grid points, same units, when keep_points
};

/// Throws std::invalid_argument for samples < 2 or an empty grid.
WorkspaceResult sweep_workspace(const Mechanism& mechanism, WorkspaceOptions options);

}  // namespace talus::kinematics
