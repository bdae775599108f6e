#include "talus/sessions/plan_validation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <new>
#include <numbers>
#include <tuple>

#include "parallel_ranges.hpp"
#include "plan_suggestions.hpp"
#include "pose_limits.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/range_limits.hpp"
#include "talus/sessions/setpoint_tolerances.hpp"
#include "talus/sessions/violation_wording.hpp"

namespace talus::sessions {
namespace {

using kinematics::RangeOfMotion;

/// The limiter's speed check divides by the run clock's tick (n + 1) / rate - n / rate, which rounding can
/// make a few parts in 1e9 shorter than 1 / rate over a 4-hour plan: the validator's bound is a part per
/// million tighter than the limiter's.
constexpr double kStepSpeedTightening = 1.0 - 1e-6;

/// What the limiter checks between consecutive setpoints: no leg faster, from one sample to the next, than
/// the speed limit with the limiter's allowance. A move one sample long has zero analytic speed at both
/// ends, so only this sees it. Reported against the profile's limit, as the analytic speed is.
void collect_step_speed(const TrajectorySample& sample, const TrajectorySample& next, double rate_hz,
                        double max_speed_m_s, std::vector<detail::Breach>& breaches) {
    const double allowed_m_s = max_speed_m_s * kSetpointSpeedAllowance * kStepSpeedTightening;
    for (int leg = 0; leg < 3; ++leg) {
        const double step_speed_m_s = std::abs(next.lengths_m[leg] - sample.lengths_m[leg]) * rate_hz;
        if (!(step_speed_m_s <= allowed_m_s)) {
            // One breach per leg and sample: the worse of the analytic and the step speed.
            auto same_leg = std::find_if(breaches.begin(), breaches.end(), [&](const detail::Breach& breach) {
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
                   const std::optional<RangeOfMotion>& patient, std::vector<detail::Breach>& breaches) {
    for (int axis = 0; axis < 3; ++axis) {
        const double value = angles_deg[axis];
        const AxisBounds bounds = axis_bounds(axis, clinical, patient);
        if (bounds.above(value)) {
            breaches.push_back({bounds.max_is_pain_free ? Limit::kPatientRange : Limit::kClinicalRange, -1,
                                axis, value, bounds.range.max_deg, "deg"});
        } else if (bounds.below(value)) {
            breaches.push_back({bounds.min_is_pain_free ? Limit::kPatientRange : Limit::kClinicalRange, -1,
                                axis, value, bounds.range.min_deg, "deg"});
        }
    }
}

/// Merges consecutive samples that break the same limit in the same repetition into one violation.
class ViolationRuns {
  public:
    void add(std::size_t sample_index, const TrajectorySample& sample, const detail::Breach& breach) {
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
    const detail::PoseLimits pose_limits(mechanism,
                                         detail::effective_condition_bound(options.condition_bound),
                                         options.ankle_axis_height_m.value_or(mechanism.ankle_axis_height_m));
    const double max_speed = *mechanism.max_actuator_speed_m_s;
    const std::size_t count = trajectory.samples.size();
    // Every sample is checked on its own (in parallel); merging into runs of samples is done in order after.
    std::vector<std::vector<detail::Breach>> breaches(trajectory.samples.size());
    detail::for_each_range(trajectory.samples.size(), [&](std::size_t begin, std::size_t end) {
        std::vector<detail::Breach> pose_breaches;
        for (std::size_t index = begin; index < end; ++index) {
            const TrajectorySample& sample = trajectory.samples[index];
            // Holds and rests repeat one pose for many samples: its pose limits are checked once.
            if (index == begin || sample.angles_rad != trajectory.samples[index - 1].angles_rad) {
                pose_breaches.clear();
                pose_limits.collect(sample.angles_rad, pose_breaches);
            }
            std::vector<detail::Breach>& found = breaches[index];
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
            // The clinical range is the foot's: the sample's platform angles mirrored back.
            collect_range(
                kinematics::clinical_angles(sample.angles_rad, trajectory.side) * (180.0 / std::numbers::pi),
                clinical, options.patient_range, found);
        }
    });
    ViolationRuns runs;
    for (std::size_t index = 0; index < trajectory.samples.size(); ++index) {
        for (const detail::Breach& breach : breaches[index]) {
            runs.add(index, trajectory.samples[index], breach);
        }
    }
    ValidationReport report;
    report.violations = runs.take();
    report.samples_checked = trajectory.samples.size();
    report.duration_s = trajectory.duration_s();
    report.side = trajectory.side;
    detail::PlanSuggestions suggestions(plan, pose_limits, trajectory.side);
    for (Violation& violation : report.violations) {
        violation.suggestion = suggestions.suggest(violation);
        if (violation.suggestion) {
            violation.suggestion->text = describe_suggestion(*violation.suggestion, violation, plan);
        }
        violation.message = describe_violation(violation, plan, trajectory.rate_hz);
    }
    return report;
}

}  // namespace

kinematics::RangeOfMotion allowed_range(const kinematics::DeviceProfile& profile,
                                        const ValidationOptions& options) {
    const RangeOfMotion clinical = profile.clinical_range();
    RangeOfMotion range;
    range.abduction = axis_bounds(kinematics::kPsi, clinical, options.patient_range).range;
    range.dorsiflexion = axis_bounds(kinematics::kTheta, clinical, options.patient_range).range;
    range.eversion = axis_bounds(kinematics::kPhi, clinical, options.patient_range).range;
    return range;
}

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
                               kinematics::FootSide side, const ValidationOptions& options) {
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile);
    return validate_trajectory(plan, expand_plan(plan, mechanism, side), profile, mechanism, options);
}

}  // namespace talus::sessions
