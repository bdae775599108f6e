#pragma once
// Internal: for each violation, the nearest setting of the exercise (or of the plan) that would remove it,
// found by walking the pose limits from neutral. The field, its value now and the value suggested; the
// words come later (violation_wording.hpp, or the console's own).
#include <map>
#include <optional>
#include <utility>

#include "pose_limits.hpp"
#include "talus/kinematics/foot_side.hpp"
#include "talus/sessions/session_plan.hpp"
#include "talus/sessions/violation.hpp"

namespace talus::sessions::detail {

class PlanSuggestions {
  public:
    /// Both must outlive this. The plan's poses are the side's foot's; the limits are the platform's.
    PlanSuggestions(const SessionPlan& plan, const PoseLimits& limits, kinematics::FootSide side)
        : plan_(plan), limits_(limits), side_(side) {}

    /// Nothing when no single setting helps (neutral itself breaks the limit, say).
    std::optional<Suggestion> suggest(const Violation& violation);

  private:
    std::optional<Suggestion> for_range(const Violation& violation) const;
    std::optional<Suggestion> for_speed(const Violation& violation) const;
    std::optional<Suggestion> for_pose(const Violation& violation);
    double peak_over_mean(const Violation& violation) const;
    /// Walks from neutral towards end and returns the last value whose pose passes (end when all do).
    double reachable_along_axis(int axis, double end);
    double largest_ellipse_scale(const Exercise& exercise) const;
    /// Whether the foot's pose (degrees) passes once mirrored onto the platform.
    bool passes(const Eigen::Vector3d& clinical_deg) const {
        return limits_.passes(kinematics::platform_angles(clinical_deg, side_));
    }

    const SessionPlan& plan_;
    const PoseLimits& limits_;
    kinematics::FootSide side_;
    std::map<std::pair<int, double>, double> reach_cache_;
};

}  // namespace talus::sessions::detail
