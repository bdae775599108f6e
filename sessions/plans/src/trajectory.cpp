#include "talus/sessions/trajectory.hpp"

#include <algorithm>
#include <new>

#include "parallel_ranges.hpp"
#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/enum_names.hpp"
#include "talus/kinematics/jacobian.hpp"
#include "talus/sessions/plan_json.hpp"
#include "trajectory_segments.hpp"

namespace talus::sessions {
namespace {

constexpr EnumNames<SamplePhase, 4> kPhaseNames{{{
    {SamplePhase::kGlide, "glide"},
    {SamplePhase::kMove, "move"},
    {SamplePhase::kHold, "hold"},
    {SamplePhase::kRest, "rest"},
}}};

TrajectorySample make_sample(const kinematics::Mechanism& mechanism, const kinematics::Angles& signs,
                             const detail::Segment& segment, double t_s, double local_t_s) {
    const detail::SegmentState state = detail::evaluate(segment, local_t_s);
    TrajectorySample sample;
    sample.t_s = t_s;
    sample.angles_rad = (state.angles_deg * (std::numbers::pi / 180.0)).cwiseProduct(signs);
    sample.angular_velocity_rad_s = (state.velocity_deg_s * (std::numbers::pi / 180.0)).cwiseProduct(signs);
    Eigen::Matrix3d jacobian;
    sample.lengths_m = kinematics::lengths_with_orientation_jacobian(
        mechanism, kinematics::device_pose(mechanism, sample.angles_rad), jacobian);
    sample.leg_speeds_m_s = jacobian * sample.angular_velocity_rad_s;
    sample.exercise_index = segment.exercise_index;
    sample.repetition = segment.repetition;
    sample.phase = segment.phase;
    return sample;
}

}  // namespace

std::string_view phase_name(SamplePhase phase) {
    return kPhaseNames.name(phase);
}

Trajectory expand_plan(const SessionPlan& plan, const kinematics::Mechanism& mechanism,
                       kinematics::FootSide side) {
    const detail::SegmentPlan segments = detail::plan_segments(plan);
    Trajectory trajectory;
    trajectory.rate_hz = segments.rate_hz;
    trajectory.side = side;
    const kinematics::Angles signs = kinematics::clinical_to_platform_signs(side);
    const double period_s = 1.0 / segments.rate_hz;
    // Where each segment starts, so that any range of ticks finds its segment by binary search.
    std::vector<long long> first_tick;
    first_tick.reserve(segments.segments.size());
    long long tick = 0;
    for (const detail::Segment& segment : segments.segments) {
        first_tick.push_back(tick);
        tick += segment.ticks;
    }
    const std::size_t total = static_cast<std::size_t>(segments.total_ticks) + 1;
    try {
        trajectory.samples.resize(total);
    } catch (const std::bad_alloc&) {
        // At most 4 hours at 500 Hz (7.2 million samples); a machine short of memory is told so in words.
        throw PlanError(
            "", "not enough memory to expand the plan into its " + std::to_string(total) + " samples");
    }
    detail::for_each_range(total, [&](std::size_t begin, std::size_t end) {
        std::size_t index = static_cast<std::size_t>(
            std::upper_bound(first_tick.begin(), first_tick.end(), static_cast<long long>(begin)) -
            first_tick.begin() - 1);
        for (std::size_t k = begin; k < end; ++k) {
            const long long at = static_cast<long long>(k);
            while (index + 1 < first_tick.size() && first_tick[index + 1] <= at) {
                ++index;
            }
            // The last sample (k == total_ticks) closes the last piece: back at neutral, at rest.
            const detail::Segment& segment = segments.segments[index];
            trajectory.samples[k] = make_sample(mechanism, signs, segment, static_cast<double>(at) * period_s,
                                                static_cast<double>(at - first_tick[index]) * period_s);
        }
    });

    const std::size_t exercise_count = segments.exercise_first_tick.size();
    for (std::size_t index = 0; index < exercise_count; ++index) {
        ExerciseSpan span;
        span.exercise_index = static_cast<int>(index);
        span.first_sample = static_cast<std::size_t>(segments.exercise_first_tick[index]);
        span.end_sample = index + 1 < exercise_count
                              ? static_cast<std::size_t>(segments.exercise_first_tick[index + 1])
                              : trajectory.samples.size();
        span.start_s = static_cast<double>(span.first_sample) * period_s;
        span.end_s = static_cast<double>(span.end_sample - 1) * period_s;
        trajectory.exercises.push_back(span);
    }
    return trajectory;
}

double plan_duration_s(const SessionPlan& plan) {
    const detail::SegmentPlan segments = detail::plan_segments(plan);
    return static_cast<double>(segments.total_ticks) / segments.rate_hz;
}

}  // namespace talus::sessions
