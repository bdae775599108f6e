#pragma once
// The validation report as `talus-cli validate` prints it.
#include <string>

#include "talus/sessions/violation.hpp"

namespace talus::sessions {

/// {"valid": false, "samples_checked": N, "side": "right", "duration_s": T, "violations": [{...}, ...]}; a
/// suggestion's
/// field is its path in the plan file.
std::string validation_report_to_json(const ValidationReport& report);

}  // namespace talus::sessions
