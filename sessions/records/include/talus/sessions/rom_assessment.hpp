#pragma once
// A range-of-motion assessment: the pain-free range a clinician measured on one day. The latest one is the
// patient's range that every plan for them is validated against.
#include <cstdint>
#include <optional>
#include <string>

#include "talus/kinematics/device_profile.hpp"

namespace talus::sessions {

/// Where an assessment's numbers came from: typed in from a goniometer (manual), or the platform's measured
/// pose where the patient said stop while the therapist jogged each direction (device).
enum class AssessmentSource { kManual, kDevice };
/// "manual", "device".
std::string_view assessment_source_name(AssessmentSource source);
std::optional<AssessmentSource> assessment_source_from_name(std::string_view name);

/// How an assessment was taken, beyond its numbers.
struct AssessmentOrigin {
    AssessmentSource source = AssessmentSource::kManual;
    /// A device measurement: the jog's speed, and the jog run it was measured in.
    std::optional<double> jog_speed_deg_s;
    std::optional<std::int64_t> jog_run_id;
    bool operator==(const AssessmentOrigin&) const = default;
};

struct RomAssessment {
    std::int64_t id = 0;
    std::int64_t patient_id = 0;
    std::string assessed_at;              // ISO 8601 UTC
    kinematics::RangeOfMotion pain_free;  // degrees, each axis's signed convention
    std::string notes;
    std::optional<std::string> assessed_by;  // the user who recorded it; none before accounts
    AssessmentOrigin origin;                 // manual for every assessment recorded before it was kept
};

}  // namespace talus::sessions
