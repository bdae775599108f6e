// IK per pose, batch IK, FK per solve, the paper's 150^3 orientational sweep, one statics solve and the
// whole-range requirements check, the per-sample ankle shift and session leg force, and the Workspace
// screen's per-axis support force, on the shipped profiles.
// bench/kinematics/compare_with_numpy runs the sweep here and in NumPy side by side.
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "talus/kinematics/kinematics.hpp"

namespace {

using namespace talus::kinematics;

Mechanism shipped(const char* name) {
    return make_mechanism(
        load_device_profile(std::string(TALUS_RESOURCE_DIR) + "/devices/" + name + ".json"));
}

std::vector<Pose> clinical_poses(const Mechanism& mechanism, int count) {
    std::mt19937 engine(7);
    std::uniform_real_distribution<double> psi(-10, 10), theta(-20, 30), phi(-10, 20);
    std::vector<Pose> poses;
    for (int i = 0; i < count; ++i) {
        poses.push_back(device_pose(mechanism, angles_from_degrees(psi(engine), theta(engine), phi(engine))));
    }
    return poses;
}

void BM_InverseKinematicsGeometric(benchmark::State& state) {
    const Mechanism mechanism = shipped("default");
    const std::vector<Pose> poses = clinical_poses(mechanism, 1024);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(inverse_kinematics_geometric(mechanism, poses[i++ & 1023]));
    }
}
BENCHMARK(BM_InverseKinematicsGeometric);

void BM_InverseKinematicsScrew(benchmark::State& state) {
    const Mechanism mechanism = shipped("default");
    const std::vector<Pose> poses = clinical_poses(mechanism, 1024);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(inverse_kinematics_screw(mechanism, poses[i++ & 1023]));
    }
}
BENCHMARK(BM_InverseKinematicsScrew);

void BM_InverseKinematicsBatch(benchmark::State& state) {
    const Mechanism mechanism = shipped("default");
    const std::vector<Pose> poses = clinical_poses(mechanism, static_cast<int>(state.range(0)));
    std::vector<LegLengths> lengths(poses.size());
    for (auto _ : state) {
        inverse_kinematics_batch(mechanism, poses, lengths);
        benchmark::DoNotOptimize(lengths.data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_InverseKinematicsBatch)->Arg(180000);  // a 30-minute plan at 100 Hz

void BM_ForwardKinematicsFromNeutral(benchmark::State& state) {
    const Mechanism mechanism = shipped("default");
    std::vector<LegLengths> lengths;
    for (const Pose& pose : clinical_poses(mechanism, 1024)) {
        lengths.push_back(inverse_kinematics_geometric(mechanism, pose));
    }
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(forward_kinematics(mechanism, lengths[i++ & 1023]));
    }
}
BENCHMARK(BM_ForwardKinematicsFromNeutral);

// What the streamer does: the measured lengths of each sample, from the previous sample's pose.
void BM_ForwardKinematicsTracking(benchmark::State& state) {
    const Mechanism mechanism = shipped("default");
    std::vector<Angles> path;
    std::vector<LegLengths> lengths;
    for (int i = 0; i < 1000; ++i) {
        const double t = i / 100.0;
        path.push_back(angles_from_degrees(8 * std::sin(t), 25 * std::sin(1.3 * t), 15 * std::cos(0.7 * t)));
        lengths.push_back(inverse_kinematics_geometric(mechanism, device_pose(mechanism, path.back())));
    }
    std::size_t i = 1;
    ForwardKinematicsOptions options;
    for (auto _ : state) {
        options.initial_angles_rad = path[i - 1];
        benchmark::DoNotOptimize(forward_kinematics(mechanism, lengths[i], options));
        i = i == 999 ? 1 : i + 1;
    }
}
BENCHMARK(BM_ForwardKinematicsTracking);

void BM_OrientationSweep150(benchmark::State& state) {
    const Mechanism mechanism = shipped("paper");
    WorkspaceOptions options;
    options.threads = static_cast<int>(state.range(0));
    for (auto _ : state) {
        benchmark::DoNotOptimize(sweep_workspace(mechanism, options).reachable);
    }
    state.SetItemsProcessed(state.iterations() * 150 * 150 * 150);
}
BENCHMARK(BM_OrientationSweep150)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

// One load at one pose: J_w, its SVD (condition number and solve) and the pivot reaction.
void BM_StaticsSolve(benchmark::State& state) {
    const Mechanism mechanism = shipped("default");
    const std::vector<Pose> poses = clinical_poses(mechanism, 1024);
    const PlatformLoad load{Eigen::Vector3d(0, 0, -250), Eigen::Vector3d(-0.2, 0.06, 0.005),
                            Eigen::Vector3d::Zero()};
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(solve_statics(mechanism, poses[i++ & 1023].angles_rad, load));
    }
}
BENCHMARK(BM_StaticsSolve);

// talus-cli requirements on default.json: the reach of each direction (0.1 degree walk), every combination
// of the range (1 degree grid, 33 201 poses), 250 N at the plate's corners at every one of them, and the
// six mobilisations; one thread.
void BM_RequirementsCheckWholeRange(benchmark::State& state) {
    const DeviceProfile profile =
        load_device_profile(std::string(TALUS_RESOURCE_DIR) + "/devices/default.json");
    for (auto _ : state) {
        benchmark::DoNotOptimize(check_requirements(profile).rows.size());
    }
}
BENCHMARK(BM_RequirementsCheckWholeRange)->Unit(benchmark::kMillisecond);

// What plan validation and the composer's margins do at every sample besides the rest: the ankle axis'
// shift (one rotation matrix, a product) and the worst leg force of a session (one statics map, eight
// couple senses).
void BM_AnkleAxisShift(benchmark::State& state) {
    const Mechanism mechanism = shipped("default");
    const std::vector<Pose> poses = clinical_poses(mechanism, 1024);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(
            ankle_axis_shift(mechanism, poses[i++ & 1023].angles_rad, 0.08).shift_norm_m());
    }
}
BENCHMARK(BM_AnkleAxisShift);

void BM_SessionLegForce(benchmark::State& state) {
    const Mechanism mechanism = shipped("default");
    const std::vector<Pose> poses = clinical_poses(mechanism, 1024);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(session_leg_force(mechanism, poses[i++ & 1023].angles_rad));
    }
}
BENCHMARK(BM_SessionLegForce);

// The Workspace screen's per-axis plot: the support load at the plate's corners over the whole range once
// per axis, one axis held at each degree (3 x 33 201 poses x 4 corners); one thread.
void BM_SupportForceAlongEachAxis(benchmark::State& state) {
    const DeviceProfile profile =
        load_device_profile(std::string(TALUS_RESOURCE_DIR) + "/devices/default.json");
    const Mechanism mechanism = make_mechanism(profile);
    const LoadCases cases = profile.effective_load_cases();
    for (auto _ : state) {
        for (int axis = 0; axis < 3; ++axis) {
            benchmark::DoNotOptimize(
                support_leg_force_along_axis(mechanism, profile.clinical_range(), cases, axis, 1.0).size());
        }
    }
}
BENCHMARK(BM_SupportForceAlongEachAxis)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
