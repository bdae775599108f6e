#pragma once
// A patient as the clinic keeps them: a pseudonymous code (unique per clinic) and what the therapist needs.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace talus::sessions {

enum class Side { kLeft, kRight };
/// "left", "right".
std::string_view side_name(Side side);
std::optional<Side> side_from_name(std::string_view name);

/// What a clinician enters for a new patient; only the code is required.
struct NewPatient {
    std::string code;
    std::string name;
    std::optional<int> birth_year;
    std::string sport;
    std::optional<Side> injured_side;
    std::string notes;
};

struct Patient {
    std::int64_t id = 0;
    std::string code;
    std::string name;
    std::optional<int> birth_year;
    std::string sport;
    std::optional<Side> injured_side;
    std::string notes;
    std::string created_at;  // ISO 8601 UTC, "2026-12-14T00:45:42Z"
};

}  // namespace talus::sessions
