#pragma once
// JSON shapes of the store's records, shared by the patients, runs and replay subcommands.
#include <nlohmann/json.hpp>

#include "talus/sessions/patient.hpp"
#include "talus/sessions/rom_assessment.hpp"
#include "talus/sessions/run_record.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::cli {

nlohmann::json to_json(const sessions::Patient& patient);
nlohmann::json to_json(const sessions::RomAssessment& assessment);
/// Without the frozen plan and profile (they are long); replay shows them.
nlohmann::json to_json(const sessions::RunRecord& run);
nlohmann::json to_json(const sessions::StoredEvent& event);

}  // namespace talus::cli
