#pragma once
// A run's log that waits outside the database: rows a run saved to a recovery file because the database
// would not take them (a server gone during the run and still gone when the run was closed, a full disk).
// The console lists them for the database it has open and imports them on the clinician's word: the rows
// join their run, the file is removed, and the audit trail notes the import. The file of the run the device
// is playing now is listed but not imported (the run may still add to it).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "talus/sessions/run_record.hpp"
#include "talus/sessions/run_recovery.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::clinic {

struct WaitingRunLog {
    /// What keeps a log from being imported now, the first that applies, in this order.
    enum class Blocker {
        kNone,
        kUnreadable,    // file.problem says why (not a recovery file, another account's, ...)
        kStillWritten,  // a run on this computer holds its lock
        kRunPlaying,    // its run is the one the device plays now
        kRunNotHere,    // its run is not in this database
    };

    sessions::PendingRecovery file;
    /// The run the file belongs to, as the database has it; none when it is not there (a file of a
    /// database with the same name, or of one restored from an older copy).
    std::optional<sessions::RunRecord> run;
    bool run_is_playing = false;

    Blocker blocker() const;
    /// blocker() in English words; empty when it can be imported.
    std::string why_not_importable() const;
};

/// The files that wait for `store`'s database, oldest first.
std::vector<WaitingRunLog> waiting_run_logs(const sessions::SessionStore& store,
                                            std::optional<std::int64_t> run_in_progress);

struct ImportedRunLog {
    sessions::RecoveredRows rows;
    /// Empty when the file was removed; otherwise why it was not (its rows are in the database all the same,
    /// and importing it again adds nothing).
    std::string file_not_removed;
};

/// Imports the file into its run and removes it. Throws sessions::StoreError naming the file and why nothing
/// was imported (why_not_importable, or what the reader or the database refused).
ImportedRunLog import_waiting_run_log(sessions::SessionStore& store, const WaitingRunLog& log);

/// What became of one waiting log when it was tried.
struct RunLogImportAttempt {
    WaitingRunLog log;
    std::optional<ImportedRunLog> imported;
    std::string refusal;  // why not, when not imported (why_not_importable, or what the import refused)
};

/// import_waiting_run_log, its refusal kept as words rather than thrown.
RunLogImportAttempt try_import_waiting_run_log(sessions::SessionStore& store, WaitingRunLog log);

/// Tries every log that waits for `store`'s database, oldest first: the console when its database is back
/// (and on asking), talus-cli db recover --all. Each import is whole or nothing and one refused does not
/// hold back the others.
std::vector<RunLogImportAttempt> import_waiting_run_logs(sessions::SessionStore& store,
                                                         std::optional<std::int64_t> run_in_progress);

}  // namespace talus::clinic
