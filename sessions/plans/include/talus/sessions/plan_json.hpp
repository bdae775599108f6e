#pragma once
// Plan files: {"format": "talus-plan", "version": 1, "name": ..., "patient": ..., "rate_hz": 100,
// "transition_speed_deg_s": 10, "warm_up": {"repetitions": 2, "range_fraction": 0.5}, "source": ...,
// "notes": ..., "exercises": [...]}. An exercise: {"movement": "dorsiflexion", "from_deg": -15,
// "to_deg": 20, "speed_deg_s": 10, "repetitions": 10, "hold_s": 2, "rest_s": 5, "profile": "minimum-jerk",
// "accel_deg_s2": 40, "notes": ...}; circumduction takes "dorsiflexion_deg": [lo, hi] and
// "eversion_deg": [lo, hi] instead of from/to; keyframes take "keyframes": [{"psi_deg", "theta_deg",
// "phi_deg", "time_s"}, ...]. Unknown fields are errors (a typo must not silently become a default), and so
// are a key given twice in one object, nesting deeper than 64 levels, text that is not UTF-8 and files over
// 16 MiB (kinematics::parse_strict). Every number has a range (plan_limits.hpp, docs/plan-limits.md).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "talus/sessions/session_plan.hpp"

namespace talus::sessions {

/// A plan that cannot be used. path() is the JSON path of the field at fault, e.g.
/// "exercises[2].speed_deg_s" ("" for the document as a whole); file() the plan file when there is one;
/// what() is "<file>: <path>: <what is wrong>" without the parts that are empty; reason() the last part.
class PlanError : public std::runtime_error {
  public:
    PlanError(std::string path, const std::string& message, std::string file = {})
        : std::runtime_error(joined(file, path, message)),
          path_(std::move(path)),
          reason_(message),
          file_(std::move(file)) {}
    const std::string& path() const { return path_; }
    const std::string& reason() const { return reason_; }
    const std::string& file() const { return file_; }

  private:
    static std::string joined(const std::string& file, const std::string& path, const std::string& message) {
        std::string text = file.empty() ? "" : file + ": ";
        return text + (path.empty() ? message : path + ": " + message);
    }

    std::string path_;
    std::string reason_;
    std::string file_;
};

inline constexpr int kPlanFormatVersion = 1;

/// Whether a plan's text (its name, patient code, source and notes) is held to the rules of plan_limits.hpp.
enum class PlanText {
    kChecked,
    /// A plan frozen into the database before those rules (a run's, a saved one): read as it was recorded,
    /// so that nothing recorded becomes unreadable; its numbers are checked all the same.
    kAsRecorded,
};

/// Throws PlanError and nothing else (no library's exception or words reach the caller).
SessionPlan parse_plan(std::string_view json_text, PlanText text = PlanText::kChecked);
/// As parse_plan; every PlanError names the file (a missing, unreadable or too large one too).
SessionPlan load_plan(const std::filesystem::path& file);
/// The plan as the JSON parse_plan reads back to an equal plan (indented, for files and frozen copies).
std::string plan_to_json(const SessionPlan& plan);
/// Throws PlanError naming the field when a hand-built plan (the composer's) breaks a rule of the format:
/// every number in its range, non-empty ranges, increasing keyframes, at most 1000 exercises and 10 000
/// keyframes an exercise, at most 100 000 moves, at most 4 hours long, keyframe times a trapezoid can meet,
/// and its text bounded and free of control characters and bidirectional controls (PlanText::kChecked).
void check_plan(const SessionPlan& plan, PlanText text = PlanText::kChecked);

}  // namespace talus::sessions
