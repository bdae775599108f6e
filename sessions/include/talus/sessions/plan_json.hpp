#pragma once
// Plan files: {"format": "talus-plan", "version": 1, "name": ..., "patient": ..., "rate_hz": 100,
// "transition_speed_deg_s": 10, "warm_up": {"repetitions": 2, "range_fraction": 0.5}, "source": ...,
// "notes": ..., "exercises": [...]}. An exercise: {"movement": "dorsiflexion", "from_deg": -15,
// "to_deg": 20, "speed_deg_s": 10, "repetitions": 10, "hold_s": 2, "rest_s": 5, "profile": "minimum-jerk",
// "accel_deg_s2": 40, "notes": ...}; circumduction takes "dorsiflexion_deg": [lo, hi] and
// "eversion_deg": [lo, hi] instead of from/to; keyframes take "keyframes": [{"psi_deg", "theta_deg",
// "phi_deg", "time_s"}, ...]. Unknown fields are errors (a typo must not silently become a default).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "talus/sessions/session_plan.hpp"

namespace talus::sessions {

/// A plan that cannot be used. path() is the JSON path of the field at fault, e.g.
/// "exercises[2].speed_deg_s" ("" for the document as a whole); what() is "<path>: <what is wrong>".
class PlanError : public std::runtime_error {
  public:
    PlanError(std::string path, const std::string& message)
        : std::runtime_error(path.empty() ? message : path + ": " + message), path_(std::move(path)) {}
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

inline constexpr int kPlanFormatVersion = 1;

SessionPlan parse_plan(std::string_view json_text);
/// As parse_plan (callers name the file in their messages); a missing or unreadable file is a PlanError
/// naming the file.
SessionPlan load_plan(const std::filesystem::path& file);
/// The plan as the JSON parse_plan reads back to an equal plan (indented, for files and frozen copies).
std::string plan_to_json(const SessionPlan& plan);
/// Throws PlanError naming the field when a hand-built plan (the composer's) breaks a rule of the format:
/// finite numbers, positive speeds and rates, repetitions >= 1, non-empty ranges, increasing keyframes, ...
void check_plan(const SessionPlan& plan);

}  // namespace talus::sessions
