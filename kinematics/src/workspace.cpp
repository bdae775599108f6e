#include "talus/kinematics/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "axis_distribution_weighted.hpp"
#include "reachability.hpp"
#include "talus/kinematics/angles.hpp"

namespace talus::kinematics {
namespace {

// How often each grid value of each axis occurs among the reachable poses, and (optionally) the poses.
struct SweepTally {
    std::array<std::vector<std::int64_t>, 3> counts;
    std::vector<Eigen::Vector3d> points;
    std::int64_t reachable = 0;

    explicit SweepTally(int samples) {
        for (auto& axis : counts) {
            axis.assign(samples, 0);
        }
    }
    void add(int i, int j, int k, const Eigen::Vector3d& point, bool keep_point) {
        ++counts[0][i];
        ++counts[1][j];
        ++counts[2][k];
        ++reachable;
        if (keep_point) {
            points.push_back(point);
        }
    }
    void merge(SweepTally&& other) {
        for (int axis = 0; axis < 3; ++axis) {
            for (std::size_t v = 0; v < counts[axis].size(); ++v) {
                counts[axis][v] += other.counts[axis][v];
            }
        }
        reachable += other.reachable;
        points.insert(points.end(), other.points.begin(), other.points.end());
    }
};

struct GridValues {
    std::array<std::vector<double>, 3> values;  // degrees or metres
    GridValues(const std::array<AxisGrid, 3>& grid, int samples) {
        for (int axis = 0; axis < 3; ++axis) {
            for (int index = 0; index < samples; ++index) {
                values[axis].push_back(grid[axis].at(index, samples));
            }
        }
    }
};

// Orientation sweep over the psi indices [first, last). Because every B_i lies in the platform plane
// (b_z = 0), R b = b_x R e_x + b_y R e_y, and with R = Rz Ry Rx(phi) only R e_y = c W1 + s W2 depends on phi
// (c, s its cosine and sine; W1, W2 the orthonormal second and third columns of Rz Ry). So for each
// (psi, theta) and leg, with P = pivot - A + b_x Rz Ry e_x:
//     |L|^2 = |P|^2 + b_y^2 + 2 b_y c (P . W1) + 2 b_y s (P . W2)      (c^2 + s^2 = 1, W1 . W2 = 0)
// is linear in (c, s): three multiply-adds per leg and pose, exact, with no square root. Joint angles,
// when the profile limits them, are then checked only for poses inside the stroke.
void sweep_orientation_slice(const Mechanism& m, const GridValues& grid, int first, int last, bool keep,
                             SweepTally& tally) {
    const detail::StrokeLimits limits(m);
    const int n = static_cast<int>(grid.values[0].size());
    std::array<std::vector<double>, 3> cosines, sines;
    for (int axis = 0; axis < 3; ++axis) {
        for (double value : grid.values[axis]) {
            cosines[axis].push_back(std::cos(radians(value)));
            sines[axis].push_back(std::sin(radians(value)));
        }
    }
    std::vector<unsigned char> inside(n);
    for (int i = first; i < last; ++i) {
        Eigen::Matrix3d rz;
        rz << cosines[0][i], -sines[0][i], 0, sines[0][i], cosines[0][i], 0, 0, 0, 1;
        for (int j = 0; j < n; ++j) {
            Eigen::Matrix3d ry;
            ry << cosines[1][j], 0, sines[1][j], 0, 1, 0, -sines[1][j], 0, cosines[1][j];
            const Eigen::Matrix3d rzy = rz * ry;
            std::array<double, 3> constant, along_cos, along_sin;
            for (int leg = 0; leg < 3; ++leg) {
                const double bx = m.platform_joints_m(0, leg), by = m.platform_joints_m(1, leg);
                const Eigen::Vector3d p = m.pivot_m - m.base_joints_m.col(leg) + bx * rzy.col(0);
                constant[leg] = p.squaredNorm() + by * by;
                along_cos[leg] = 2.0 * by * p.dot(rzy.col(1));
                along_sin[leg] = 2.0 * by * p.dot(rzy.col(2));
            }
            for (int k = 0; k < n; ++k) {
                bool ok = true;
                for (int leg = 0; leg < 3; ++leg) {
                    const double squared =
                        constant[leg] + along_cos[leg] * cosines[2][k] + along_sin[leg] * sines[2][k];
                    ok &= squared >= limits.min_squared_m2 && squared <= limits.max_squared_m2;
                }
                inside[k] = ok;
            }
            for (int k = 0; k < n; ++k) {
                if (!inside[k]) {
                    continue;
                }
                if (limits.has_joint_limits) {
                    Eigen::Matrix3d rotation;
                    rotation.col(0) = rzy.col(0);
                    rotation.col(1) = cosines[2][k] * rzy.col(1) + sines[2][k] * rzy.col(2);
                    rotation.col(2) = -sines[2][k] * rzy.col(1) + cosines[2][k] * rzy.col(2);
                    if (!detail::reachable(m, limits, rotation, m.pivot_m)) {
                        continue;
                    }
                }
                tally.add(i, j, k, {grid.values[0][i], grid.values[1][j], grid.values[2][k]}, keep);
            }
        }
    }
}

void sweep_position_slice(const Mechanism& m, const GridValues& grid, int first, int last, bool keep,
                          SweepTally& tally) {
    const detail::StrokeLimits limits(m);
    const int n = static_cast<int>(grid.values[0].size());
    const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
    for (int i = first; i < last; ++i) {
        for (int j = 0; j < n; ++j) {
            for (int k = 0; k < n; ++k) {
                const Eigen::Vector3d p(grid.values[0][i], grid.values[1][j], grid.values[2][k]);
                if (detail::reachable(m, limits, identity, p)) {
                    tally.add(i, j, k, p, keep);
                }
            }
        }
    }
}

int thread_count(int requested, int samples) {
    const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::clamp(requested > 0 ? requested : hardware, 1, samples);
}

}  // namespace

std::array<AxisGrid, 3> WorkspaceOptions::default_grid(WorkspaceKind kind) {
    if (kind == WorkspaceKind::kPosition) {
        return {AxisGrid{-0.5, 0.5}, AxisGrid{-0.5, 0.5}, AxisGrid{0.0, 1.0}};
    }
    return {AxisGrid{-90.0, 90.0}, AxisGrid{-90.0, 90.0}, AxisGrid{-90.0, 90.0}};
}

WorkspaceResult sweep_workspace(const Mechanism& mechanism, WorkspaceOptions options) {
    if (options.samples < 2) {
        throw std::invalid_argument("workspace sweep: samples per axis must be at least 2");
    }
    const std::array<AxisGrid, 3> axes = options.grid.value_or(WorkspaceOptions::default_grid(options.kind));
    for (const AxisGrid& axis : axes) {
        if (!std::isfinite(axis.lo) || !std::isfinite(axis.hi) || !(axis.lo < axis.hi)) {
            throw std::invalid_argument("workspace sweep: every grid axis needs finite lo < hi");
        }
    }
    const int n = options.samples;
    const GridValues grid(axes, n);
    const int threads = thread_count(options.threads, n);
    std::vector<SweepTally> tallies(threads, SweepTally(n));
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t) {
        const int first = n * t / threads, last = n * (t + 1) / threads;
        workers.emplace_back([&, t, first, last] {
            if (options.kind == WorkspaceKind::kOrientation) {
                sweep_orientation_slice(mechanism, grid, first, last, options.keep_points, tallies[t]);
            } else {
                sweep_position_slice(mechanism, grid, first, last, options.keep_points, tallies[t]);
            }
        });
    }
    for (auto& worker : workers) {
        worker.join();
    }
    SweepTally total(n);
    for (auto& tally : tallies) {
        total.merge(std::move(tally));
    }
    WorkspaceResult result;
    result.kind = options.kind;
    result.samples = n;
    result.evaluated = static_cast<std::int64_t>(n) * n * n;
    result.reachable = total.reachable;
    for (int axis = 0; axis < 3; ++axis) {
        result.axes[axis] = detail::distribution_of_sorted_counts(grid.values[axis], total.counts[axis],
                                                                  options.histogram_bins);
    }
    result.points = std::move(total.points);
    return result;
}

}  // namespace talus::kinematics
