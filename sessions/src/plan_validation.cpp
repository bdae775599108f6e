#include "talus/sessions/plan_validation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <new>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "parallel_ranges.hpp"
#include "talus/kinematics/angles.hpp"
#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/kinematics/forward_kinematics.hpp"
#include "talus/kinematics/jacobian.hpp"
#include "talus/kinematics/pose_check.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/setpoint_tolerances.hpp"

namespace talus::sessions {
namespace {

using kinematics::AngleRange;
using kinematics::RangeOfMotion;

constexpr double kRangeToleranceDeg = 1e-9;
constexpr double kSuggestionStepDeg = 0.1;
constexpr double kSpeedMargin = 0.95;  // suggest a little below the limit, not on it
/// The limiter judges each setpoint's pose from forward kinematics solved to kSetpointPoseTolerance_m, so
/// the pose it checks may differ from the planned one by that much in the lengths and, through the inverse
/// Jacobian, by about 1e-7 rad in the joints (condition number 50, 0.1 m/rad): the validator checks the
/// stroke and the joints that much inside the profile's limits, so that it is never the looser of the two.
constexpr double kStrokeMargin_m = 2.0 * kSetpointPoseTolerance_m;
constexpr double kJointMargin_rad = 1e-6;
/// The limiter's speed check divides by the run clock's tick (n + 1) / rate - n / rate, which rounding can
/// make a few parts in 1e9 shorter than 1 / rate over a 4-hour plan: the validator's bound is a part per
/// million tighter than the limiter's.
constexpr double kStepSpeedTightening = 1.0 - 1e-6;
constexpr std::array<const char*, 3> kAxisNames{"abduction", "dorsiflexion", "eversion"};
constexpr std::array<const char*, 3> kAxisFields{"psi_deg", "theta_deg", "phi_deg"};

std::string number(double value, int precision = 4) {
    std::ostringstream text;
    text.precision(precision);
    text << value;
    return text.str();
}

std::string exercise_path(int index) {
    return "exercises[" + std::to_string(index) + "]";
}

Limit from_pose_limit(kinematics::PoseLimit limit) {
    switch (limit) {
        case kinematics::PoseLimit::kNotFinite:
            return Limit::kNotFinite;
        case kinematics::PoseLimit::kStrokeMin:
            return Limit::kStrokeMin;
        case kinematics::PoseLimit::kStrokeMax:
            return Limit::kStrokeMax;
        case kinematics::PoseLimit::kUniversalJoint:
            return Limit::kUniversalJoint;
        case kinematics::PoseLimit::kSphericalJoint:
            return Limit::kSphericalJoint;
    }
    return Limit::kNotFinite;
}

bool is_range_limit(Limit limit) {
    return limit == Limit::kClinicalRange || limit == Limit::kPatientRange;
}

/// One sample's breach of one limit, before consecutive samples are merged.
struct Breach {
    Limit limit;
    int leg = -1;
    int axis = -1;
    double value = 0.0;
    double bound = 0.0;
    const char* unit = "";
    bool between_samples = false;  // actuator speed from one sample to the next, not at the sample
    double excess() const { return std::abs(value - bound); }
};

/// The mechanism with its stroke and joint limits narrowed by the margins above.
kinematics::Mechanism inside_the_limiters_view(const kinematics::Mechanism& mechanism) {
    kinematics::Mechanism narrowed = mechanism;
    narrowed.stroke_min_m += kStrokeMargin_m;
    narrowed.stroke_max_m -= kStrokeMargin_m;
    for (std::optional<double>* limit :
         {&narrowed.universal_joint_max_rad, &narrowed.spherical_joint_max_rad}) {
        if (*limit) {
            **limit -= kJointMargin_rad;
        }
    }
    return narrowed;
}

/// The limits that depend on the pose alone (what a suggested range must also pass).
class PoseLimits {
  public:
    PoseLimits(const kinematics::Mechanism& mechanism, double condition_bound)
        : mechanism_(mechanism),
          checked_(inside_the_limiters_view(mechanism)),
          condition_bound_(condition_bound) {}

    void collect(const kinematics::Angles& angles_rad, std::vector<Breach>& breaches) const {
        const kinematics::Pose pose = kinematics::device_pose(mechanism_, angles_rad);
        if (!pose.is_finite()) {
            breaches.push_back({Limit::kNotFinite, -1, -1, 0.0, 0.0, ""});
            return;
        }
        // The same verdict as check_pose, several times cheaper; the report is built only for a failing pose.
        if (!kinematics::is_pose_reachable(checked_, pose)) {
            const kinematics::PoseCheck check = kinematics::check_pose(checked_, pose);
            for (const kinematics::PoseViolation& violation : check.violations) {
                const Limit limit = from_pose_limit(violation.limit);
                const bool stroke = limit == Limit::kStrokeMin || limit == Limit::kStrokeMax;
                breaches.push_back({limit, violation.leg, -1, violation.value,
                                    profile_bound(limit, violation.bound), stroke ? "m" : "deg"});
            }
        }
        const Eigen::Matrix3d jacobian = kinematics::orientation_jacobian(mechanism_, pose);
        if (clearly_within_condition_bound(jacobian)) {
            return;
        }
        const double condition = kinematics::conditioning(jacobian).condition_number;
        if (!(condition <= condition_bound_)) {
            breaches.push_back({Limit::kConditionNumber, -1, -1, std::isfinite(condition) ? condition : 1e300,
                                condition_bound_, ""});
        }
    }

    bool passes(const Eigen::Vector3d& angles_deg) const {
        std::vector<Breach> breaches;
        collect(angles_deg * (std::numbers::pi / 180.0), breaches);
        return breaches.empty();
    }

  private:
    /// The profile's own limit for a violation found against the narrowed mechanism (what the user set).
    double profile_bound(Limit limit, double narrowed_bound) const {
        switch (limit) {
            case Limit::kStrokeMin:
                return mechanism_.stroke_min_m;
            case Limit::kStrokeMax:
                return mechanism_.stroke_max_m;
            case Limit::kUniversalJoint:
                return kinematics::degrees(mechanism_.universal_joint_max_rad.value_or(0.0));
            case Limit::kSphericalJoint:
                return kinematics::degrees(mechanism_.spherical_joint_max_rad.value_or(0.0));
            default:
                return narrowed_bound;
        }
    }

    /// The closed-form eigenvalues of J^T J are far cheaper than the SVD behind kinematics::conditioning and
    /// accurate for well-conditioned matrices; only poses that come within a factor of two of the bound
    /// (or are ill-conditioned enough for that estimate to lose precision) get the exact SVD.
    bool clearly_within_condition_bound(const Eigen::Matrix3d& jacobian) const {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
        solver.computeDirect(jacobian.transpose() * jacobian, Eigen::EigenvaluesOnly);
        const Eigen::Vector3d& squared = solver.eigenvalues();  // ascending
        const double screening_bound = 0.5 * condition_bound_;
        return squared[0] > 0.0 && std::isfinite(squared[2]) &&
               squared[2] < screening_bound * screening_bound * squared[0];
    }

    const kinematics::Mechanism& mechanism_;
    kinematics::Mechanism checked_;
    double condition_bound_;
};

/// The condition bound the validator applies: the one asked for, but never looser than what the limiter's
/// forward kinematics accepts (its 1-norm condition number is at most 3 times the 2-norm one used here).
double effective_condition_bound(double asked) {
    return std::min(asked, kinematics::ForwardKinematicsOptions{}.max_condition_number / 3.0);
}

/// What the limiter checks between consecutive setpoints: no leg faster, from one sample to the next, than
/// the speed limit with the limiter's allowance. A move one sample long has zero analytic speed at both
/// ends, so only this sees it. Reported against the profile's limit, as the analytic speed is.
void collect_step_speed(const TrajectorySample& sample, const TrajectorySample& next, double rate_hz,
                        double max_speed_m_s, std::vector<Breach>& breaches) {
    const double allowed_m_s = max_speed_m_s * kSetpointSpeedAllowance * kStepSpeedTightening;
    for (int leg = 0; leg < 3; ++leg) {
        const double step_speed_m_s = std::abs(next.lengths_m[leg] - sample.lengths_m[leg]) * rate_hz;
        if (!(step_speed_m_s <= allowed_m_s)) {
            // One breach per leg and sample: the worse of the analytic and the step speed.
            auto same_leg = std::find_if(breaches.begin(), breaches.end(), [&](const Breach& breach) {
                return breach.limit == Limit::kActuatorSpeed && breach.leg == leg;
            });
            const double value = std::isfinite(step_speed_m_s) ? step_speed_m_s : 1e300;
            if (same_leg == breaches.end()) {
                breaches.push_back({Limit::kActuatorSpeed, leg, -1, value, max_speed_m_s, "m/s", true});
            } else if (value > same_leg->value) {
                same_leg->value = value;
                same_leg->between_samples = true;
            }
        }
    }
}

void collect_range(const Eigen::Vector3d& angles_deg, const RangeOfMotion& clinical,
                   const std::optional<RangeOfMotion>& patient, std::vector<Breach>& breaches) {
    for (int axis = 0; axis < 3; ++axis) {
        const double value = angles_deg[axis];
        // The binding bound on each side is the tighter of the clinical and the patient's range.
        const AngleRange& device = clinical.axis(axis);
        double upper = device.max_deg;
        double lower = device.min_deg;
        Limit upper_limit = Limit::kClinicalRange;
        Limit lower_limit = Limit::kClinicalRange;
        if (patient) {
            if (patient->axis(axis).max_deg < upper) {
                upper = patient->axis(axis).max_deg;
                upper_limit = Limit::kPatientRange;
            }
            if (patient->axis(axis).min_deg > lower) {
                lower = patient->axis(axis).min_deg;
                lower_limit = Limit::kPatientRange;
            }
        }
        if (value > upper + kRangeToleranceDeg) {
            breaches.push_back({upper_limit, -1, axis, value, upper, "deg"});
        } else if (value < lower - kRangeToleranceDeg) {
            breaches.push_back({lower_limit, -1, axis, value, lower, "deg"});
        }
    }
}

/// Merges consecutive samples that break the same limit in the same repetition into one violation.
class ViolationRuns {
  public:
    void add(std::size_t sample_index, const TrajectorySample& sample, const Breach& breach) {
        const auto key = std::make_tuple(static_cast<int>(breach.limit), breach.leg, breach.axis);
        auto open = open_.find(key);
        if (open != open_.end() && open->second.last_sample + 1 == sample_index) {
            Violation& violation = violations_[open->second.violation];
            if (violation.exercise_index == sample.exercise_index &&
                violation.repetition == sample.repetition && violation.phase == sample.phase) {
                violation.end_s = sample.t_s;
                if (breach.excess() > std::abs(violation.value - violation.bound)) {
                    violation.value = breach.value;
                    violation.bound = breach.bound;
                    violation.between_samples = breach.between_samples;
                }
                open->second.last_sample = sample_index;
                return;
            }
        }
        Violation violation;
        violation.limit = breach.limit;
        violation.exercise_index = sample.exercise_index;
        violation.repetition = sample.repetition;
        violation.phase = sample.phase;
        violation.leg = breach.leg;
        violation.axis = breach.axis;
        violation.start_s = sample.t_s;
        violation.end_s = sample.t_s;
        violation.value = breach.value;
        violation.bound = breach.bound;
        violation.unit = breach.unit;
        violation.between_samples = breach.between_samples;
        violations_.push_back(violation);
        open_[key] = {sample_index, violations_.size() - 1};
    }

    std::vector<Violation> take() { return std::move(violations_); }

  private:
    struct Open {
        std::size_t last_sample;
        std::size_t violation;
    };
    std::map<std::tuple<int, int, int>, Open> open_;
    std::vector<Violation> violations_;
};

Eigen::Vector3d axis_pose(int axis, double value_deg) {
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();
    angles[axis] = value_deg;
    return angles;
}

int movement_axis(Movement movement) {
    switch (movement) {
        case Movement::kAbduction:
            return kinematics::kPsi;
        case Movement::kDorsiflexion:
            return kinematics::kTheta;
        case Movement::kEversion:
            return kinematics::kPhi;
        default:
            return -1;
    }
}

double round_inwards(double value, double bound_is_upper) {
    const double steps = value / kSuggestionStepDeg;
    return (bound_is_upper ? std::floor(steps + 1e-9) : std::ceil(steps - 1e-9)) * kSuggestionStepDeg;
}

/// Suggestions: the nearest setting of the exercise (or the plan) that would remove a violation.
class SuggestionMaker {
  public:
    SuggestionMaker(const SessionPlan& plan, const PoseLimits& limits) : plan_(plan), limits_(limits) {}

    std::optional<Suggestion> suggest(const Violation& violation) {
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

  private:
    std::optional<Suggestion> for_range(const Violation& violation) const {
        const Exercise& exercise = plan_.exercises[violation.exercise_index];
        const std::string path = exercise_path(violation.exercise_index);
        const bool upper = violation.value > violation.bound;
        const double suggested = round_inwards(violation.bound, upper);
        const std::string which =
            violation.limit == Limit::kPatientRange ? "the patient's pain-free " : "the device's clinical ";
        const std::string reason =
            " (" + which + kAxisNames[violation.axis] + " limit " + number(violation.bound) + " deg)";
        auto beyond = [&](double value) { return upper ? value > violation.bound : value < violation.bound; };
        if (movement_axis(exercise.movement) == violation.axis) {
            const bool to_is_beyond =
                beyond(exercise.to_deg) &&
                (!beyond(exercise.from_deg) || std::abs(exercise.to_deg) >= std::abs(exercise.from_deg));
            const std::string field = to_is_beyond ? "to_deg" : "from_deg";
            const double current = to_is_beyond ? exercise.to_deg : exercise.from_deg;
            return Suggestion{
                path + "." + field, current, suggested,
                "set " + field + " from " + number(current) + " to " + number(suggested) + reason};
        }
        if (exercise.movement == Movement::kCircumduction && violation.axis != kinematics::kPsi) {
            const bool theta = violation.axis == kinematics::kTheta;
            const DegreeRange& range = theta ? exercise.dorsiflexion_range : exercise.eversion_range;
            const int end = beyond(range.to_deg) ? 1 : 0;
            const double current = end == 1 ? range.to_deg : range.from_deg;
            const std::string field =
                std::string(theta ? "dorsiflexion_deg" : "eversion_deg") + "[" + std::to_string(end) + "]";
            return Suggestion{
                path + "." + field, current, suggested,
                "set " + field + " from " + number(current) + " to " + number(suggested) + reason};
        }
        if (exercise.movement == Movement::kKeyframes) {
            std::optional<std::size_t> worst;
            for (std::size_t i = 0; i < exercise.keyframes.size(); ++i) {
                const double value = keyframe_axis(exercise.keyframes[i], violation.axis);
                if (beyond(value) &&
                    (!worst || std::abs(value - violation.bound) >
                                   std::abs(keyframe_axis(exercise.keyframes[*worst], violation.axis) -
                                            violation.bound))) {
                    worst = i;
                }
            }
            if (worst) {
                const std::string field =
                    "keyframes[" + std::to_string(*worst) + "]." + kAxisFields[violation.axis];
                const double current = keyframe_axis(exercise.keyframes[*worst], violation.axis);
                return Suggestion{
                    path + "." + field, current, suggested,
                    "set " + field + " from " + number(current) + " to " + number(suggested) + reason};
            }
        }
        return std::nullopt;  // neutral itself is outside the range: no setting of this exercise helps
    }

    std::optional<Suggestion> for_speed(const Violation& violation) const {
        // A speed between two samples is the mean over a move one sample long; stretched, the move's
        // profile peaks above its mean (minimum jerk by 1.875, a cosine by pi/2, a trapezoid by up to 2).
        const double factor = violation.bound / violation.value * kSpeedMargin /
                              (violation.between_samples ? peak_over_mean(violation) : 1.0);
        const Exercise& exercise = plan_.exercises[violation.exercise_index];
        const std::string path = exercise_path(violation.exercise_index);
        const std::string reason = " (leg " + std::to_string(violation.leg + 1) + " reached " +
                                   number(violation.value) + " m/s, the actuators' limit is " +
                                   number(violation.bound) + " m/s)";
        auto slower = [&](double speed) { return std::max(0.5, std::floor(speed * factor * 2.0) / 2.0); };
        if (violation.phase == SamplePhase::kGlide) {
            const double suggested = slower(plan_.transition_speed_deg_s);
            return Suggestion{"transition_speed_deg_s", plan_.transition_speed_deg_s, suggested,
                              "lower transition_speed_deg_s from " + number(plan_.transition_speed_deg_s) +
                                  " to " + number(suggested) + reason};
        }
        if (exercise.movement == Movement::kKeyframes) {
            const std::size_t last = exercise.keyframes.size() - 1;
            const double current = exercise.keyframes[last].time_s;
            const double suggested = std::ceil(current / factor * 10.0) / 10.0;
            return Suggestion{path + ".keyframes[" + std::to_string(last) + "].time_s", current, suggested,
                              "stretch the keyframe times by " + number(suggested / current, 3) +
                                  " (the last one from " + number(current) + " s to " + number(suggested) +
                                  " s)" + reason};
        }
        const double suggested = slower(exercise.speed_deg_s);
        return Suggestion{
            path + ".speed_deg_s", exercise.speed_deg_s, suggested,
            "lower speed_deg_s from " + number(exercise.speed_deg_s) + " to " + number(suggested) + reason};
    }

    double peak_over_mean(const Violation& violation) const {
        const MotionProfile profile = violation.phase == SamplePhase::kGlide
                                          ? MotionProfile::kMinimumJerk
                                          : plan_.exercises[violation.exercise_index].profile;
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

    std::optional<Suggestion> for_pose(const Violation& violation) {
        const Exercise& exercise = plan_.exercises[violation.exercise_index];
        const std::string path = exercise_path(violation.exercise_index);
        const std::string reason = " (" + std::string(limit_name(violation.limit)) + ")";
        if (const int axis = movement_axis(exercise.movement); axis >= 0) {
            for (const bool to_end : {true, false}) {
                const double end = to_end ? exercise.to_deg : exercise.from_deg;
                const double reachable = reachable_along_axis(axis, end);
                if (std::abs(reachable - end) > 1e-9) {
                    const std::string field = to_end ? "to_deg" : "from_deg";
                    if (reachable == 0.0 && !limits_.passes(Eigen::Vector3d::Zero())) {
                        return std::nullopt;
                    }
                    return Suggestion{path + "." + field, end, reachable,
                                      "set " + field + " from " + number(end) + " to " + number(reachable) +
                                          ", the farthest the device reaches along " + kAxisNames[axis] +
                                          reason};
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
            const DegreeRange& phi = exercise.eversion_range;
            const double suggested = std::round(theta.to_deg * scale * 10.0) / 10.0;
            return Suggestion{path + ".dorsiflexion_deg[1]", theta.to_deg, suggested,
                              "scale both ranges by " + number(scale, 2) + ": dorsiflexion_deg [" +
                                  number(theta.from_deg * scale, 3) + ", " + number(theta.to_deg * scale, 3) +
                                  "], eversion_deg [" + number(phi.from_deg * scale, 3) + ", " +
                                  number(phi.to_deg * scale, 3) + "]" + reason};
        }
        for (std::size_t i = 0; i < exercise.keyframes.size(); ++i) {
            const Keyframe& keyframe = exercise.keyframes[i];
            const Eigen::Vector3d angles(keyframe.psi_deg, keyframe.theta_deg, keyframe.phi_deg);
            if (limits_.passes(angles)) {
                continue;
            }
            double scale = 1.0;
            while (scale > 0.0 && !limits_.passes(angles * scale)) {
                scale -= 0.05;
            }
            if (scale <= 1e-9) {
                return std::nullopt;
            }
            int axis = 0;
            angles.cwiseAbs().maxCoeff(&axis);
            const std::string field = "keyframes[" + std::to_string(i) + "]." + kAxisFields[axis];
            const double suggested = std::round(angles[axis] * scale * 10.0) / 10.0;
            return Suggestion{path + "." + field, angles[axis], suggested,
                              "move keyframe " + std::to_string(i) + " towards neutral by a factor " +
                                  number(scale, 2) + " (" + field + " " + number(angles[axis]) + " to " +
                                  number(suggested) + ")" + reason};
        }
        return std::nullopt;
    }

    static double keyframe_axis(const Keyframe& keyframe, int axis) {
        return axis == 0 ? keyframe.psi_deg : axis == 1 ? keyframe.theta_deg : keyframe.phi_deg;
    }

    /// Walks from neutral towards end and returns the last value whose pose passes (end when all do).
    double reachable_along_axis(int axis, double end) {
        const auto key = std::make_pair(axis, end);
        if (const auto cached = reach_cache_.find(key); cached != reach_cache_.end()) {
            return cached->second;
        }
        const double direction = end >= 0.0 ? 1.0 : -1.0;
        double last_good = 0.0;
        const int steps = static_cast<int>(std::ceil(std::abs(end) / kSuggestionStepDeg));
        for (int step = 0; step <= steps; ++step) {
            const double value = step == steps ? end : direction * step * kSuggestionStepDeg;
            if (!limits_.passes(axis_pose(axis, value))) {
                break;
            }
            last_good = value;
        }
        reach_cache_[key] = last_good;
        return last_good;
    }

    double largest_ellipse_scale(const Exercise& exercise) const {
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
                all_pass = limits_.passes(Eigen::Vector3d(0.0, t, p));
            }
            if (all_pass) {
                return scale;
            }
        }
        return 0.0;
    }

    const SessionPlan& plan_;
    const PoseLimits& limits_;
    std::map<std::pair<int, double>, double> reach_cache_;
};

std::string describe(const Violation& violation, const SessionPlan& plan, double rate_hz) {
    std::ostringstream text;
    text << "exercise " << violation.exercise_index + 1;
    if (violation.exercise_index < static_cast<int>(plan.exercises.size())) {
        text << " (" << movement_name(plan.exercises[violation.exercise_index].movement) << ")";
    }
    if (violation.repetition >= 0) {
        text << ", repetition " << violation.repetition + 1;
    } else {
        text << ", " << phase_name(violation.phase);
    }
    text << ", " << number(violation.start_s, 6) << "-" << number(violation.end_s, 6) << " s: ";
    switch (violation.limit) {
        case Limit::kNotFinite:
            text << "the pose is not a finite number";
            break;
        case Limit::kStrokeMin:
        case Limit::kStrokeMax:
            text << "leg " << violation.leg + 1 << " length " << number(violation.value) << " m "
                 << (violation.limit == Limit::kStrokeMax ? "above the stroke maximum "
                                                          : "below the stroke minimum ")
                 << number(violation.bound) << " m";
            break;
        case Limit::kUniversalJoint:
        case Limit::kSphericalJoint:
            text << "leg " << violation.leg + 1 << " "
                 << (violation.limit == Limit::kUniversalJoint ? "universal" : "spherical") << " joint at "
                 << number(violation.value) << " deg, beyond its limit " << number(violation.bound) << " deg";
            break;
        case Limit::kActuatorSpeed:
            if (violation.between_samples) {
                text << "leg " << violation.leg + 1 << " jumps " << number(violation.value * 1000.0 / rate_hz)
                     << " mm from one sample to the next (" << number(violation.value)
                     << " m/s), above the actuator limit " << number(violation.bound) << " m/s";
            } else {
                text << "leg " << violation.leg + 1 << " moves at " << number(violation.value)
                     << " m/s, above the actuator limit " << number(violation.bound) << " m/s";
            }
            break;
        case Limit::kConditionNumber:
            text << "orientation Jacobian condition number "
                 << (violation.value >= 1e300 ? std::string("infinite (a singular pose)")
                                              : number(violation.value))
                 << " above the bound " << number(violation.bound) << " (too close to a singular pose)";
            break;
        case Limit::kClinicalRange:
        case Limit::kPatientRange:
            text << kAxisNames[violation.axis] << " " << number(violation.value) << " deg "
                 << (violation.value > violation.bound ? "above" : "below")
                 << (violation.limit == Limit::kPatientRange ? " the patient's pain-free " : " the clinical ")
                 << (violation.value > violation.bound ? "maximum " : "minimum ") << number(violation.bound)
                 << " deg";
            break;
    }
    if (violation.suggestion) {
        text << "; suggestion: " << violation.suggestion->text;
    }
    return text.str();
}

}  // namespace

std::string_view limit_name(Limit limit) {
    switch (limit) {
        case Limit::kNotFinite:
            return "not_finite";
        case Limit::kStrokeMin:
            return "stroke_min";
        case Limit::kStrokeMax:
            return "stroke_max";
        case Limit::kUniversalJoint:
            return "universal_joint";
        case Limit::kSphericalJoint:
            return "spherical_joint";
        case Limit::kActuatorSpeed:
            return "actuator_speed";
        case Limit::kConditionNumber:
            return "condition_number";
        case Limit::kClinicalRange:
            return "clinical_range";
        case Limit::kPatientRange:
            return "patient_range";
    }
    return "unknown";
}

kinematics::RangeOfMotion allowed_range(const kinematics::DeviceProfile& profile,
                                        const ValidationOptions& options) {
    RangeOfMotion range = profile.clinical_range();
    if (options.patient_range) {
        auto narrow = [](AngleRange& allowed, const AngleRange& patient) {
            allowed.min_deg = std::max(allowed.min_deg, patient.min_deg);
            allowed.max_deg = std::min(allowed.max_deg, patient.max_deg);
        };
        narrow(range.abduction, options.patient_range->abduction);
        narrow(range.dorsiflexion, options.patient_range->dorsiflexion);
        narrow(range.eversion, options.patient_range->eversion);
    }
    return range;
}

namespace {

ValidationReport check_samples(const SessionPlan& plan, const Trajectory& trajectory,
                               const kinematics::DeviceProfile& profile,
                               const kinematics::Mechanism& mechanism, const ValidationOptions& options) {
    if (!mechanism.max_actuator_speed_m_s) {
        // Never "no check": the limiter would hold every setpoint to the device's speed all the same.
        throw kinematics::ProfileError("max_actuator_speed_m_s",
                                       "the device profile '" + profile.name +
                                           "' has no max_actuator_speed_m_s: a plan cannot be checked for "
                                           "speed without the actuators' speed limit");
    }
    const RangeOfMotion clinical = profile.clinical_range();
    const PoseLimits pose_limits(mechanism, effective_condition_bound(options.condition_bound));
    const double max_speed = *mechanism.max_actuator_speed_m_s;
    const std::size_t count = trajectory.samples.size();
    // Every sample is checked on its own (in parallel); merging into runs of samples is done in order after.
    std::vector<std::vector<Breach>> breaches(trajectory.samples.size());
    detail::for_each_range(trajectory.samples.size(), [&](std::size_t begin, std::size_t end) {
        std::vector<Breach> pose_breaches;
        for (std::size_t index = begin; index < end; ++index) {
            const TrajectorySample& sample = trajectory.samples[index];
            // Holds and rests repeat one pose for many samples: its pose limits are checked once.
            if (index == begin || sample.angles_rad != trajectory.samples[index - 1].angles_rad) {
                pose_breaches.clear();
                pose_limits.collect(sample.angles_rad, pose_breaches);
            }
            std::vector<Breach>& found = breaches[index];
            found = pose_breaches;
            for (int leg = 0; leg < 3; ++leg) {
                const double speed = std::abs(sample.leg_speeds_m_s[leg]);
                if (!(speed <= max_speed)) {
                    found.push_back({Limit::kActuatorSpeed, leg, -1, speed, max_speed, "m/s"});
                }
            }
            // The step to the next sample belongs to this one's segment (a move one sample long starts
            // here).
            if (index + 1 < count) {
                collect_step_speed(sample, trajectory.samples[index + 1], trajectory.rate_hz, max_speed,
                                   found);
            }
            collect_range(sample.angles_rad * (180.0 / std::numbers::pi), clinical, options.patient_range,
                          found);
        }
    });
    ViolationRuns runs;
    for (std::size_t index = 0; index < trajectory.samples.size(); ++index) {
        for (const Breach& breach : breaches[index]) {
            runs.add(index, trajectory.samples[index], breach);
        }
    }
    ValidationReport report;
    report.violations = runs.take();
    report.samples_checked = trajectory.samples.size();
    report.duration_s = trajectory.duration_s();
    SuggestionMaker suggestions(plan, pose_limits);
    for (Violation& violation : report.violations) {
        violation.suggestion = suggestions.suggest(violation);
        violation.message = describe(violation, plan, trajectory.rate_hz);
    }
    return report;
}

}  // namespace

ValidationReport validate_trajectory(const SessionPlan& plan, const Trajectory& trajectory,
                                     const kinematics::DeviceProfile& profile,
                                     const kinematics::Mechanism& mechanism,
                                     const ValidationOptions& options) {
    try {
        return check_samples(plan, trajectory, profile, mechanism, options);
    } catch (const std::bad_alloc&) {
        throw PlanError("", "not enough memory to check the plan's " +
                                std::to_string(trajectory.samples.size()) + " samples");
    }
}

ValidationReport validate_plan(const SessionPlan& plan, const kinematics::DeviceProfile& profile,
                               const ValidationOptions& options) {
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile);
    return validate_trajectory(plan, expand_plan(plan, mechanism), profile, mechanism, options);
}

std::string validation_report_to_json(const ValidationReport& report) {
    nlohmann::json out;
    out["valid"] = report.valid();
    out["samples_checked"] = report.samples_checked;
    out["duration_s"] = report.duration_s;
    out["violations"] = nlohmann::json::array();
    for (const Violation& violation : report.violations) {
        nlohmann::json item;
        item["limit"] = std::string(limit_name(violation.limit));
        item["exercise"] = violation.exercise_index;
        item["repetition"] = violation.repetition;
        item["phase"] = std::string(phase_name(violation.phase));
        if (violation.leg >= 0) {
            item["leg"] = violation.leg;  // 0-based, as every index in this output
        }
        if (violation.axis >= 0) {
            item["axis"] = kAxisNames[violation.axis];
        }
        item["start_s"] = violation.start_s;
        item["end_s"] = violation.end_s;
        item["value"] = violation.value;
        item["bound"] = violation.bound;
        item["unit"] = violation.unit;
        if (violation.limit == Limit::kActuatorSpeed) {
            item["between_samples"] = violation.between_samples;
        }
        if (violation.suggestion) {
            item["suggestion"] = {{"field", violation.suggestion->field},
                                  {"current", violation.suggestion->current},
                                  {"suggested", violation.suggestion->suggested},
                                  {"text", violation.suggestion->text}};
        }
        item["message"] = violation.message;
        out["violations"].push_back(item);
    }
    return out.dump(2) + "\n";
}

}  // namespace talus::sessions
