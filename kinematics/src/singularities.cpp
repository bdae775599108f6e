#include "talus/kinematics/singularities.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include <Eigen/LU>

#include "talus/kinematics/angles.hpp"
#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/inverse_kinematics_geometric.hpp"
#include "talus/kinematics/jacobian.hpp"
#include "talus/kinematics/range_grid.hpp"
#include "talus/kinematics/rotation.hpp"

namespace talus::kinematics {
namespace {

constexpr double kSingularCondition = 1e8;

bool is_singular(const Eigen::Matrix3d& jacobian, double singular_condition) {
    return !(conditioning(jacobian).condition_number <= singular_condition);
}

int orientation_group(std::vector<Eigen::Matrix3d>& seen, const Eigen::Matrix3d& rotation) {
    for (std::size_t g = 0; g < seen.size(); ++g) {
        if ((seen[g] - rotation).cwiseAbs().maxCoeff() < 1e-9) {
            return static_cast<int>(g);
        }
    }
    seen.push_back(rotation);
    return static_cast<int>(seen.size()) - 1;
}

int count_groups(const std::vector<AngleSetSingularity>& sets, bool AngleSetSingularity::*singular) {
    std::vector<int> groups;
    for (const auto& set : sets) {
        if (set.*singular && std::find(groups.begin(), groups.end(), set.orientation_group) == groups.end()) {
            groups.push_back(set.orientation_group);
        }
    }
    return static_cast<int>(groups.size());
}

double distance_to_box_deg(const Eigen::Vector3d& pose_deg, const RangeOfMotion& range) {
    double squared = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
        const AngleRange& r = range.axis(axis);
        const double outside = std::max({r.min_deg - pose_deg[axis], 0.0, pose_deg[axis] - r.max_deg});
        squared += outside * outside;
    }
    return std::sqrt(squared);
}

double condition_at(const Mechanism& mechanism, const Eigen::Vector3d& pose_deg) {
    const Angles angles = angles_from_degrees(pose_deg[0], pose_deg[1], pose_deg[2]);
    return conditioning(angular_velocity_jacobian(mechanism, device_pose(mechanism, angles)))
        .condition_number;
}

struct Nearest {
    double distance_deg = std::numeric_limits<double>::infinity();
    Eigen::Vector3d pose_deg = Eigen::Vector3d::Zero();
    void offer(double distance, const Eigen::Vector3d& pose) {
        if (distance < distance_deg) {
            distance_deg = distance;
            pose_deg = pose;
        }
    }
};

// Every orientation on a grid over [-90, 90]^3, split over threads by psi: the nearest pose beyond the
// bound and the nearest singular one.
void search_nearest(const Mechanism& mechanism, const RangeOfMotion& range, double bound, double step_deg,
                    Nearest& ill, Nearest& singular) {
    const int n = static_cast<int>(std::floor(180.0 / step_deg)) + 1;
    const int threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 64u));
    std::mutex merge;
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t) {
        workers.emplace_back([&, t] {
            Nearest local_ill, local_singular;
            for (int i = t; i < n; i += threads) {
                for (int j = 0; j < n; ++j) {
                    for (int k = 0; k < n; ++k) {
                        const Eigen::Vector3d pose(-90.0 + i * step_deg, -90.0 + j * step_deg,
                                                   -90.0 + k * step_deg);
                        const double distance = distance_to_box_deg(pose, range);
                        if (distance >= local_ill.distance_deg) {
                            continue;  // a nearer ill-conditioned pose is already known
                        }
                        const double condition = condition_at(mechanism, pose);
                        if (!(condition <= bound)) {
                            local_ill.offer(distance, pose);
                        }
                        if (!(condition <= kSingularCondition)) {
                            local_singular.offer(distance, pose);
                        }
                    }
                }
            }
            const std::lock_guard lock(merge);
            ill.offer(local_ill.distance_deg, local_ill.pose_deg);
            singular.offer(local_singular.distance_deg, local_singular.pose_deg);
        });
    }
    for (auto& worker : workers) {
        worker.join();
    }
}

}  // namespace

AngleSetAnalysis singular_angle_sets(const Mechanism& mechanism, double singular_condition) {
    AngleSetAnalysis analysis;
    std::vector<Eigen::Matrix3d> rotations;
    constexpr std::array<double, 4> kQuarterTurns{0.0, 90.0, 180.0, 270.0};
    for (double psi : kQuarterTurns) {
        for (double theta : kQuarterTurns) {
            for (double phi : kQuarterTurns) {
                AngleSetSingularity set;
                set.angles_deg = {psi, theta, phi};
                const Pose pose = device_pose(mechanism, angles_from_degrees(psi, theta, phi));
                const Eigen::Matrix3d position = position_jacobian(mechanism, pose);
                const Eigen::Matrix3d orientation = orientation_jacobian(mechanism, pose);
                const Eigen::Matrix3d twist = angular_velocity_jacobian(mechanism, pose);
                set.position_determinant = position.determinant();
                set.orientation_determinant = orientation.determinant();
                set.angular_velocity_determinant = twist.determinant();
                set.position_singular = is_singular(position, singular_condition);
                set.orientation_singular = is_singular(orientation, singular_condition);
                set.mechanism_singular = is_singular(twist, singular_condition);
                set.orientation_group = orientation_group(rotations, rotation_matrix(pose.angles_rad));
                analysis.position_singular_sets += set.position_singular;
                analysis.orientation_singular_sets += set.orientation_singular;
                analysis.mechanism_singular_sets += set.mechanism_singular;
                analysis.sets.push_back(set);
            }
        }
    }
    analysis.orientation_groups = static_cast<int>(rotations.size());
    analysis.position_singular_groups = count_groups(analysis.sets, &AngleSetSingularity::position_singular);
    analysis.orientation_singular_groups =
        count_groups(analysis.sets, &AngleSetSingularity::orientation_singular);
    analysis.mechanism_singular_groups =
        count_groups(analysis.sets, &AngleSetSingularity::mechanism_singular);
    return analysis;
}

SingularityMargin singularity_margin(const Mechanism& mechanism, const RangeOfMotion& range,
                                     double condition_bound, double grid_step_deg) {
    SingularityMargin margin;
    margin.condition_bound = condition_bound;
    margin.grid_step_deg = grid_step_deg;
    // Inside the range: every combination on a grid that includes the corners.
    for_each_pose_in(range, grid_step_deg, [&](const Eigen::Vector3d& pose_deg) {
        const double condition = condition_at(mechanism, pose_deg);
        if (!(condition <= margin.worst_condition_in_range)) {
            margin.worst_condition_in_range = condition;
            margin.worst_pose_deg = pose_deg;
        }
    });
    // Outside: the nearest poor pose on a grid twice as coarse over the whole sweep range.
    Nearest ill, singular;
    search_nearest(mechanism, range, condition_bound, 2.0 * grid_step_deg, ill, singular);
    if (!(margin.worst_condition_in_range <= condition_bound)) {
        ill.offer(0.0, margin.worst_pose_deg);
    }
    if (!(margin.worst_condition_in_range <= kSingularCondition)) {
        singular.offer(0.0, margin.worst_pose_deg);
    }
    margin.distance_to_ill_conditioned_deg = ill.distance_deg;
    margin.nearest_ill_conditioned_deg = ill.pose_deg;
    margin.distance_to_singular_deg = singular.distance_deg;
    margin.nearest_singular_deg = singular.pose_deg;
    const Pose neutral = device_pose(mechanism, Angles::Zero());
    const Pose turned = device_pose(mechanism, angles_from_degrees(1.0, 0.0, 0.0));
    margin.neutral_abduction_sensitivity_m_per_deg =
        (inverse_kinematics_geometric(mechanism, turned) - inverse_kinematics_geometric(mechanism, neutral))
            .cwiseAbs()
            .maxCoeff();
    return margin;
}

}  // namespace talus::kinematics
