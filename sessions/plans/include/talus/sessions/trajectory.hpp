#pragma once
// What a plan expands to: one sample per 1/rate_hz, from neutral back to neutral, with no jump in position
// or velocity anywhere (each movement starts and ends at rest; glides join the exercises).
#include <cstddef>
#include <string_view>
#include <vector>

#include "talus/kinematics/foot_side.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"
#include "talus/sessions/session_plan.hpp"

namespace talus::sessions {

enum class SamplePhase {
    kGlide,  // neutral -> first exercise, between exercises, last exercise -> neutral
    kMove,   // a repetition's movement
    kHold,   // at rest at an end of a repetition
    kRest,   // at rest after an exercise's last repetition
};
/// "glide", "move", "hold", "rest".
std::string_view phase_name(SamplePhase phase);

/// Angles here are the platform's (psi, theta, phi; kinematics/foot_side.hpp), what the legs are solved for;
/// the plan's clinical angles are kinematics::clinical_angles(angles_rad, trajectory.side).
struct TrajectorySample {
    double t_s = 0.0;
    kinematics::Angles angles_rad = kinematics::Angles::Zero();  // the platform's psi, theta, phi
    kinematics::Angles angular_velocity_rad_s = kinematics::Angles::Zero();
    kinematics::LegLengths lengths_m = kinematics::LegLengths::Zero();
    Eigen::Vector3d leg_speeds_m_s = Eigen::Vector3d::Zero();  // d l_i / dt = J(q) * dq/dt
    int exercise_index = 0;  // the exercise this sample belongs to (a glide belongs to the one it leads to;
                             // the final glide to neutral to the last exercise)
    int repetition = -1;     // 0-based; -1 during glides and rests
    SamplePhase phase = SamplePhase::kGlide;
};

/// Where one exercise lies in the trajectory (for timelines): its samples are [first_sample, end_sample).
struct ExerciseSpan {
    int exercise_index = 0;
    double start_s = 0.0;
    double end_s = 0.0;
    std::size_t first_sample = 0;
    std::size_t end_sample = 0;
};

struct Trajectory {
    double rate_hz = 100.0;
    kinematics::FootSide side = kinematics::FootSide::kRight;  // the foot the plan was mirrored onto
    std::vector<TrajectorySample> samples;
    std::vector<ExerciseSpan> exercises;  // one per exercise, glides towards it included
    double duration_s() const { return samples.empty() ? 0.0 : samples.back().t_s; }
};

/// Every sample of the plan, mirrored onto the platform for the foot on it, with its leg lengths and speeds
/// on this mechanism. Throws PlanError
/// (plan_json.hpp) for a plan that check_plan rejects (a field out of range, longer than 4 hours, a trapezoid
/// whose keyframe interval is too short for its acceleration), or when memory runs out, in words.
Trajectory expand_plan(const SessionPlan& plan, const kinematics::Mechanism& mechanism,
                       kinematics::FootSide side);
/// The same plan's length in seconds without computing the samples (for the composer while editing).
double plan_duration_s(const SessionPlan& plan);

}  // namespace talus::sessions
