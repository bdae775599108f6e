#pragma once
// What a run's recovery file holds, as values: the header that names the run and its database, and the
// samples, measurements, events and outcome the database would not take during the run. The file itself
// (one JSON object per line, fsynced, owner-only) is written by the SampleWriter and the RunRecorder
// (src/run_recovery_file.hpp has its lines); this is the one reader of it, for the import
// (run_recovery.hpp), the console's list of what waits, and the fuzz harness (tests/fuzz/run_recovery.cpp).
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "talus/sessions/logged_sample.hpp"
#include "talus/sessions/run_event.hpp"
#include "talus/sessions/run_outcome.hpp"

namespace talus::sessions {

/// The first line: which run of which database.
struct RunRecoveryHeader {
    std::int64_t run_id = 0;
    /// The database the run is in, as recovery_database_name words it; empty in files of older versions
    /// written for a server.
    std::string database;
    std::string created_at;  // ISO 8601 UTC; empty when the file does not say
    /// The database's own id (SessionStore::database_id); empty in files of versions before it was kept.
    std::string database_id;
    bool operator==(const RunRecoveryHeader&) const = default;
};

struct RunRecoveryContents {
    RunRecoveryHeader header;
    std::vector<LoggedSample> samples;
    std::vector<Measurement> measurements;
    std::vector<RunEvent> events;
    /// How the run ended, when it could not be closed in the database.
    std::optional<RunOutcome> outcome;
    std::string ended_at;  // with an outcome
};

/// Reads a recovery file's text; `name` (the file) opens every message. Throws StoreError naming the line
/// and what is wrong with it: not JSON, not a recovery file, a version this program does not know, a
/// field missing, of the wrong type or out of its range (a time that is not finite, a sequence below 0, a
/// phase or an outcome that does not exist). Nothing is read past the first wrong line.
RunRecoveryContents parse_run_recovery(std::istream& text, const std::string& name);

/// Only the header line (for listing files without reading their samples); the same errors as
/// parse_run_recovery for that line.
RunRecoveryHeader parse_run_recovery_header(std::istream& text, const std::string& name);

/// The text of a recovery file that holds `contents`, line for line as the run would have written it:
/// parse_run_recovery gives the same contents back.
std::string run_recovery_text(const RunRecoveryContents& contents);

}  // namespace talus::sessions
