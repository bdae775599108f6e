#pragma once
// A patient as the clinic keeps them: a pseudonymous code (unique per clinic) and what the therapist needs.
//
// Text rules (checked by the store before anything is written): every field is valid UTF-8; name and sport
// are one line without control characters; notes may hold tabs and line breaks. The code is kept without
// surrounding white space, holds only printable characters (no control, invisible or unusual space
// characters), is at most kPatientCodeMaxCharacters long and is unique regardless of case: "p-001" and
// "P-001" are the same patient (Unicode simple case folding, patient_code_key).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "talus/kinematics/foot_side.hpp"

namespace talus::sessions {

/// The injured side is also the foot on the platform: plans are mirrored onto the platform by it.
using Side = kinematics::FootSide;
/// "left", "right".
std::string_view side_name(Side side);
std::optional<Side> side_from_name(std::string_view name);

inline constexpr std::size_t kPatientCodeMaxCharacters = 32;
inline constexpr std::size_t kPatientNameMaxCharacters = 200;
inline constexpr std::size_t kPatientSportMaxCharacters = 100;
inline constexpr std::size_t kNotesMaxCharacters = 10000;
/// A patient's ankle axis height above the foot plate: (0, 0.3] m, as a device profile's.
inline constexpr double kAnkleAxisHeightMax_m = 0.3;
/// Why an ankle axis height cannot be stored ("must be more than 0 cm ..."), or nothing.
std::optional<std::string> ankle_axis_height_problem(double height_m);

/// The code without surrounding white space (ASCII and Unicode spaces), as the store keeps and looks it up.
std::string trimmed_patient_code(std::string_view code);
/// Why a trimmed code cannot be stored ("has a control character (U+0009) at character 3"), or nothing.
std::optional<std::string> patient_code_problem(std::string_view code);
/// The key codes are unique by: the trimmed code with Unicode simple case folding.
std::string patient_code_key(std::string_view code);

/// What a clinician enters for a new patient; only the code is required.
struct NewPatient {
    std::string code;
    std::string name;
    std::optional<int> birth_year;
    std::string sport;
    std::optional<Side> injured_side;
    std::string notes;
    /// The height of the ankle's axis above the foot plate, metres; none: the device profile's.
    std::optional<double> ankle_axis_height_m = std::nullopt;
};

struct Patient {
    std::int64_t id = 0;
    std::string code;
    std::string name;
    std::optional<int> birth_year;
    std::string sport;
    std::optional<Side> injured_side;
    std::string notes;
    /// The height of the ankle's axis above the foot plate, metres; none: the device profile's.
    std::optional<double> ankle_axis_height_m = std::nullopt;
    std::string created_at;  // ISO 8601 UTC, "2026-12-14T00:45:42Z"
    /// Fields that were not valid UTF-8 in the file (written by an older talus) and are shown with U+FFFD
    /// replacement characters: "code", "name", "sport", "notes". Empty for every patient written now.
    std::vector<std::string> repaired_fields;
};

}  // namespace talus::sessions
