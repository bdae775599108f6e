#pragma once
// A run's recovery file read back into the database: the samples, measurements, events and outcome the
// SampleWriter and RunRecorder could not commit during the run (a disk full, a server gone) and saved
// instead (see RecordedRun::recovery_files). The console lists the files that wait for the database it has
// open (find_run_recoveries) and imports them on the clinician's word; talus-cli db recover FILE imports one.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "talus/sessions/run_record.hpp"
#include "talus/sessions/run_recovery_contents.hpp"
#include "talus/sessions/store_location.hpp"

namespace talus::sessions {

class SessionStore;

struct RecoveredRows {
    std::int64_t run_id = 0;
    /// The rows added.
    std::int64_t samples = 0;
    std::int64_t measurements = 0;
    std::int64_t events = 0;
    /// The file's rows the run held already, as the file has them (a process killed after the database
    /// took them and before it cut them from the file, or a file imported before): passed over.
    std::int64_t samples_there = 0;
    std::int64_t measurements_there = 0;
    std::int64_t events_there = 0;
    /// The outcome the file recorded, applied when the run had none.
    std::optional<RunOutcome> outcome;
};

/// Adds the file's samples, measurements and events the run lacks to it in one transaction (all of them or
/// none), then its outcome when the run has none, and notes the import in the audit trail. Rows the run
/// holds already as the file has them are passed over and counted: a file imported again adds nothing.
/// Throws StoreError naming the file (and the line, or the sample) when it is not a recovery file, a run on
/// this computer still writes to it, its run is not in this database, or a sample of it is in the run with
/// other commanded values (the file is not that run's record): nothing is imported then. The file is left
/// where it is.
RecoveredRows import_run_recovery(SessionStore& store, const std::filesystem::path& file);

/// A recovery file that waits for a database.
struct PendingRecovery {
    std::filesystem::path file;
    RunRecoveryHeader header;
    std::uintmax_t size_bytes = 0;
    /// A run on this computer still writes to it (it holds the file's lock): not to be imported yet.
    bool in_use = false;
    /// Why the file cannot be read, when it cannot (its header is then empty): it is listed all the same,
    /// so that a damaged file of this database is seen rather than silently passed over.
    std::string problem;
};

/// The recovery files in recovery_directories(database) whose header names `database` (or, unreadable,
/// whose name says they are its), oldest first. Only the first line of each is read, and at most 64 KiB of
/// it. A file of another account, or one others may write to, is never this account's: listed with that
/// problem when its name says it is the database's, passed over otherwise. Links are not followed.
std::vector<PendingRecovery> find_run_recoveries(const StoreLocation& database);

}  // namespace talus::sessions
