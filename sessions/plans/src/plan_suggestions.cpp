#include "plan_suggestions.hpp"

#include <cmath>
#include <numbers>

#include "talus/kinematics/pose.hpp"

namespace talus::sessions::detail {
namespace {

constexpr double kSuggestionStepDeg = 0.1;
constexpr double kSpeedMargin = 0.95;  // suggest a little below the limit, not on it

double round_inwards(double value, bool bound_is_upper) {
    const double steps = value / kSuggestionStepDeg;
    return (bound_is_upper ? std::floor(steps + 1e-9) : std::ceil(steps - 1e-9)) * kSuggestionStepDeg;
}

Eigen::Vector3d axis_pose(int axis, double value_deg) {
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();
    angles[axis] = value_deg;
    return angles;
}

double keyframe_axis(const Keyframe& keyframe, int axis) {
    return axis == 0 ? keyframe.psi_deg : axis == 1 ? keyframe.theta_deg : keyframe.phi_deg;
}

PlanField exercise_field(PlanSetting setting, int exercise, int index = -1, int axis = -1) {
    return PlanField{setting, exercise, index, axis};
}

}  // namespace

std::optional<Suggestion> PlanSuggestions::suggest(const Violation& violation) {
    if (violation.exercise_index < 0 ||
        violation.exercise_index >= static_cast<int>(plan_.exercises.size())) {
        return std::nullopt;
    }
    if (is_range_limit(violation.limit)) {
        return for_range(violation);
    }
    if (violation.limit == Limit::kActuatorSpeed) {
        return for_speed(violation);
    }
    return for_pose(violation);
}

std::optional<Suggestion> PlanSuggestions::for_range(const Violation& violation) const {
    const int index = violation.exercise_index;
    const Exercise& exercise = plan_.exercises[static_cast<std::size_t>(index)];
    const bool upper = violation.value > violation.bound;
    const double suggested = round_inwards(violation.bound, upper);
    auto beyond = [&](double value) { return upper ? value > violation.bound : value < violation.bound; };
    if (movement_axis(exercise.movement) == violation.axis) {
        const bool to_is_beyond =
            beyond(exercise.to_deg) &&
            (!beyond(exercise.from_deg) || std::abs(exercise.to_deg) >= std::abs(exercise.from_deg));
        return Suggestion{exercise_field(to_is_beyond ? PlanSetting::kTo : PlanSetting::kFrom, index),
                          to_is_beyond ? exercise.to_deg : exercise.from_deg, suggested};
    }
    if (exercise.movement == Movement::kCircumduction && violation.axis != kinematics::kPsi) {
        const bool theta = violation.axis == kinematics::kTheta;
        const DegreeRange& range = theta ? exercise.dorsiflexion_range : exercise.eversion_range;
        const int end = beyond(range.to_deg) ? 1 : 0;
        return Suggestion{
            exercise_field(theta ? PlanSetting::kDorsiflexionRange : PlanSetting::kEversionRange, index, end),
            end == 1 ? range.to_deg : range.from_deg, suggested};
    }
    if (exercise.movement == Movement::kKeyframes) {
        std::optional<std::size_t> worst;
        for (std::size_t i = 0; i < exercise.keyframes.size(); ++i) {
            const double value = keyframe_axis(exercise.keyframes[i], violation.axis);
            if (beyond(value) &&
                (!worst ||
                 std::abs(value - violation.bound) >
                     std::abs(keyframe_axis(exercise.keyframes[*worst], violation.axis) - violation.bound))) {
                worst = i;
            }
        }
        if (worst) {
            return Suggestion{
                exercise_field(PlanSetting::kKeyframeAngle, index, static_cast<int>(*worst), violation.axis),
                keyframe_axis(exercise.keyframes[*worst], violation.axis), suggested};
        }
    }
    return std::nullopt;  // neutral itself is outside the range: no setting of this exercise helps
}

std::optional<Suggestion> PlanSuggestions::for_speed(const Violation& violation) const {
    // A speed between two samples is the mean over a move one sample long; stretched, the move's profile
    // peaks above its mean (minimum jerk by 1.875, a cosine by pi/2, a trapezoid by up to 2).
    const double factor = violation.bound / violation.value * kSpeedMargin /
                          (violation.between_samples ? peak_over_mean(violation) : 1.0);
    const int index = violation.exercise_index;
    const Exercise& exercise = plan_.exercises[static_cast<std::size_t>(index)];
    auto slower = [&](double speed) { return std::max(0.5, std::floor(speed * factor * 2.0) / 2.0); };
    if (violation.phase == SamplePhase::kGlide) {
        return Suggestion{PlanField{PlanSetting::kTransitionSpeed}, plan_.transition_speed_deg_s,
                          slower(plan_.transition_speed_deg_s)};
    }
    if (exercise.movement == Movement::kKeyframes) {
        // Stretching the last keyframe's time slows every move by the same factor when the others follow;
        // the suggestion names the last one, the factor stands for all.
        const int last = static_cast<int>(exercise.keyframes.size()) - 1;
        const double current = exercise.keyframes[static_cast<std::size_t>(last)].time_s;
        const double suggested = std::ceil(current / factor * 10.0) / 10.0;
        return Suggestion{exercise_field(PlanSetting::kKeyframeTime, index, last), current, suggested,
                          suggested / current};
    }
    return Suggestion{exercise_field(PlanSetting::kSpeed, index), exercise.speed_deg_s,
                      slower(exercise.speed_deg_s)};
}

double PlanSuggestions::peak_over_mean(const Violation& violation) const {
    const MotionProfile profile =
        violation.phase == SamplePhase::kGlide
            ? MotionProfile::kMinimumJerk
            : plan_.exercises[static_cast<std::size_t>(violation.exercise_index)].profile;
    switch (profile) {
        case MotionProfile::kMinimumJerk:
            return 1.875;
        case MotionProfile::kCosine:
            return std::numbers::pi / 2.0;
        case MotionProfile::kTrapezoid:
            return 2.0;
    }
    return 2.0;
}

std::optional<Suggestion> PlanSuggestions::for_pose(const Violation& violation) {
    const int index = violation.exercise_index;
    const Exercise& exercise = plan_.exercises[static_cast<std::size_t>(index)];
    if (const int axis = movement_axis(exercise.movement); axis >= 0) {
        for (const bool to_end : {true, false}) {
            const double end = to_end ? exercise.to_deg : exercise.from_deg;
            const double reachable = reachable_along_axis(axis, end);
            if (std::abs(reachable - end) > 1e-9) {
                if (reachable == 0.0 && !passes(Eigen::Vector3d::Zero())) {
                    return std::nullopt;
                }
                return Suggestion{exercise_field(to_end ? PlanSetting::kTo : PlanSetting::kFrom, index), end,
                                  reachable};
            }
        }
        return std::nullopt;
    }
    if (exercise.movement == Movement::kCircumduction) {
        const double scale = largest_ellipse_scale(exercise);
        if (scale <= 0.0) {
            return std::nullopt;
        }
        const DegreeRange& theta = exercise.dorsiflexion_range;
        return Suggestion{exercise_field(PlanSetting::kDorsiflexionRange, index, 1), theta.to_deg,
                          std::round(theta.to_deg * scale * 10.0) / 10.0, scale};
    }
    for (std::size_t i = 0; i < exercise.keyframes.size(); ++i) {
        const Keyframe& keyframe = exercise.keyframes[i];
        const Eigen::Vector3d angles(keyframe.psi_deg, keyframe.theta_deg, keyframe.phi_deg);
        if (passes(angles)) {
            continue;
        }
        double scale = 1.0;
        while (scale > 0.0 && !passes(angles * scale)) {
            scale -= 0.05;
        }
        if (scale <= 1e-9) {
            return std::nullopt;
        }
        int axis = 0;
        angles.cwiseAbs().maxCoeff(&axis);
        return Suggestion{exercise_field(PlanSetting::kKeyframeAngle, index, static_cast<int>(i), axis),
                          angles[axis], std::round(angles[axis] * scale * 10.0) / 10.0, scale};
    }
    return std::nullopt;
}

double PlanSuggestions::reachable_along_axis(int axis, double end) {
    const auto key = std::make_pair(axis, end);
    if (const auto cached = reach_cache_.find(key); cached != reach_cache_.end()) {
        return cached->second;
    }
    const double direction = end >= 0.0 ? 1.0 : -1.0;
    double last_good = 0.0;
    const int steps = static_cast<int>(std::ceil(std::abs(end) / kSuggestionStepDeg));
    for (int step = 0; step <= steps; ++step) {
        const double value = step == steps ? end : direction * step * kSuggestionStepDeg;
        if (!passes(axis_pose(axis, value))) {
            break;
        }
        last_good = value;
    }
    reach_cache_[key] = last_good;
    return last_good;
}

double PlanSuggestions::largest_ellipse_scale(const Exercise& exercise) const {
    for (double scale = 1.0; scale > 1e-9; scale -= 0.05) {
        const DegreeRange& theta = exercise.dorsiflexion_range;
        const DegreeRange& phi = exercise.eversion_range;
        bool all_pass = true;
        for (int degree = 0; degree < 360 && all_pass; degree += 5) {
            const double angle = degree * std::numbers::pi / 180.0;
            const double t = scale * ((theta.from_deg + theta.to_deg) / 2.0 +
                                      (theta.to_deg - theta.from_deg) / 2.0 * std::cos(angle));
            const double p = scale * ((phi.from_deg + phi.to_deg) / 2.0 +
                                      (phi.to_deg - phi.from_deg) / 2.0 * std::sin(angle));
            all_pass = passes(Eigen::Vector3d(0.0, t, p));
        }
        if (all_pass) {
            return scale;
        }
    }
    return 0.0;
}

}  // namespace talus::sessions::detail
