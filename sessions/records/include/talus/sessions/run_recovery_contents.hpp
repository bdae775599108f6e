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

/// What a recovery file's values may be: what a run can log, with room to spare, so that a file put
/// together by hand or damaged cannot carry a time of -1e300 s or a message of 300 MB into a run.
namespace recovery_bounds {
inline constexpr std::size_t kLineMaxBytes = 256 * 1024;  // a line (an event's message and args at most)
inline constexpr std::size_t kTextMaxBytes = 16 * 1024;   // a message, an arg, a database's name
inline constexpr std::size_t kWordMaxBytes = 256;         // a kind, a code, a device state, a time stamp
inline constexpr std::size_t kArgsMax = 64;               // args of one event
inline constexpr double kTimeMax_s = 24.0 * 3600.0;       // run time: a plan lasts 4 h at most, a jog less
inline constexpr std::int64_t kSequenceMax = 50'000'000;  // a day at the streamer's 500 Hz, and more
inline constexpr std::size_t kLinesMax = 3 * 50'000'000;  // samples, measurements and events of one run
inline constexpr double kDeviceTimeMax_s = 1e9;           // a device's clock (about 30 years)
inline constexpr double kLegMax_m = 2.0;                  // no device profile has longer legs (0, 2] m
inline constexpr double kAngleMax_rad = 3.2;              // a foot's angle: beyond pi is not one
inline constexpr double kAngularRateMax_rad_s = 100.0;    // plans move at 120 deg/s (2.1 rad/s) at most
inline constexpr double kLegSpeedMax_m_s = 10.0;          // profiles' actuators: 1 m/s at most
inline constexpr int kExerciseMax = 100'000;              // plans have 1000 exercises at most
inline constexpr int kRepetitionMax = 1'000'000;          // and 1000 repetitions of each
}  // namespace recovery_bounds

/// Reads a recovery file's text; `name` (the file) opens every message. Throws StoreError naming the line
/// and what is wrong with it: not JSON, a key twice in one object, nested deeper than the format, not a
/// recovery file, a version this program does not know, a field missing, of the wrong type or out of its
/// range (recovery_bounds: a time that is not finite or beyond a day, a sequence below 0, a leg longer
/// than 2 m, a message or a line too long, a phase or an outcome that does not exist). Nothing is read
/// past the first wrong line.
RunRecoveryContents parse_run_recovery(std::istream& text, const std::string& name);

/// Only the header line (for listing files without reading their samples); the same errors as
/// parse_run_recovery for that line.
RunRecoveryHeader parse_run_recovery_header(std::istream& text, const std::string& name);

/// The text of a recovery file that holds `contents`, line for line as the run would have written it:
/// parse_run_recovery gives the same contents back.
std::string run_recovery_text(const RunRecoveryContents& contents);

}  // namespace talus::sessions
