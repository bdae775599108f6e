#pragma once
// Plans in a clinician's words: movements, signed angles ("15° plantarflexion"), profiles, limits and
// one-line summaries of exercises. Translatable (context "talus::ui", where lupdate files them).
#include <QString>

#include "talus/sessions/exercise.hpp"
#include "talus/sessions/plan_validation.hpp"

namespace talus::ui {

/// "Dorsiflexion / plantarflexion", "Circumduction", ...
QString movement_label(sessions::Movement movement);
/// A signed angle on an axis (kinematics::Axis) in words: "15° plantarflexion", "20° dorsiflexion",
/// "neutral".
QString angle_in_words(int axis, double angle_deg);
/// "Minimum jerk (smoothest)", "Cosine", "Trapezoid (constant acceleration)".
QString profile_label(sessions::MotionProfile profile);
/// "Dorsiflexion / plantarflexion: 15° plantarflexion → 20° dorsiflexion, 10 × at 10°/s"
QString exercise_summary(const sessions::Exercise& exercise);
/// "Leg too short (stroke minimum)", "Patient's pain-free range", ...
QString limit_label(sessions::Limit limit);
/// How far a violation goes past its bound, in the unit a clinician reads ("6.2 mm", "3.5°", "12 mm/s").
QString violation_excess(const sessions::Violation& violation);
/// Which limit, where, by how much and the suggested fix, as a short paragraph (rich text), in clinical
/// words; with `engineering`, the worst value and the bound as the checker has them too (the Details link).
QString violation_details(const sessions::Violation& violation, bool engineering = false);
/// The numbers behind a violation for an engineer: "Condition number of the orientation Jacobian: 3.25e+29
/// (the bound is 50)."
QString violation_engineering(const sessions::Violation& violation);
/// What a violation is, in one sentence in the console's language (sessions' own message is English).
QString violation_sentence(const sessions::Violation& violation);
/// The suggested fix in the words of the composer's form: "Set “To” of exercise 2 from 25° to 20°."
QString suggestion_in_words(const sessions::Suggestion& suggestion);
/// "3:05" from seconds.
QString clock_text(double seconds);

}  // namespace talus::ui
