#pragma once
// What validation finds: stretches of a plan that break a limit, with all that is known about each (which
// exercise, repetition, leg or axis, when, how far, the bound), and the nearest setting that would remove
// it. These are data: the console words them in the clinician's language, the CLI in the English of
// violation_wording.hpp.
#include <optional>
#include <string>
#include <vector>

#include "talus/sessions/limit.hpp"
#include "talus/sessions/plan_field.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::sessions {

/// The nearest setting of the plan that removes the violation, e.g. `to_deg` of exercise 2 from 25 to 20.
/// A composer applies it as one undoable edit (with_field_value).
struct Suggestion {
    PlanField field{};
    double current = 0.0;
    double suggested = 0.0;
    /// The factor the change stands for, where one number stands for several: a circumduction's two
    /// ranges scaled, keyframe times stretched, a keyframe moved towards neutral. 1 otherwise.
    double scale = 1.0;
    std::string text{};  // the CLI's English: "set to_deg from 25 to 20 (the patient's pain-free ...)"
};

/// One run of consecutive samples that break the same limit in the same repetition of an exercise.
struct Violation {
    Limit limit = Limit::kNotFinite;
    int exercise_index = 0;
    int repetition = -1;  // -1: in a glide or a rest
    SamplePhase phase = SamplePhase::kGlide;
    int leg = -1;   // 0-based, for stroke, joint and speed limits
    int axis = -1;  // kinematics::Axis (psi, theta, phi), for range limits
    double start_s = 0.0;
    double end_s = 0.0;
    double value = 0.0;  // the worst over the run: metres, degrees, m/s or a plain number
    double bound = 0.0;
    std::string unit;  // "m", "deg", "m/s", ""
    /// Actuator speed only: the worst value is a leg's displacement from one sample to the next times the
    /// rate (what the device's safety limiter checks), not its speed at a sample.
    bool between_samples = false;
    std::optional<Suggestion> suggestion;
    std::string message;  // the CLI's English: one sentence naming all of the above
};

struct ValidationReport {
    std::vector<Violation> violations;
    std::size_t samples_checked = 0;
    double duration_s = 0.0;
    kinematics::FootSide side = kinematics::FootSide::kRight;  // the foot the plan was checked for
    bool valid() const { return violations.empty(); }
};

}  // namespace talus::sessions
