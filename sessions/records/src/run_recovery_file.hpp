#pragma once
// Internal: where a run's log goes when the database will not take it (disk full, file gone), so that
// nothing the platform did goes unrecorded. One JSON object per line, fsynced after every write:
//
//   {"format": "talus-run-recovery", "version": 1, "database": "/.../talus.sqlite",
//    "database_id": "5f0c...", "run_id": 7, ...}      (for a server: "postgresql://anna@host/clinic"; the id
//                                                     is the database's own, SessionStore::database_id)
//   {"sample": {"sequence": 0, "t_s": 0, ...}}        every column of a LoggedSample
//   {"measurement": {"sequence": 0, ...}}             feedback that arrived after its sample was kept
//   {"event": {"t_s": 1.5, "kind": "pause", "message": "..."}}
//   {"outcome": "stopped", "ended_at": "..."}         when the run could not be closed in the database
//
// The file is created owner-only (0600) in the first place that takes it: beside the database, then
// $XDG_RUNTIME_DIR, $TMPDIR, /tmp (a full disk usually fills the database's own directory first).
// parse_run_recovery (run_recovery_contents.hpp) reads it; import_run_recovery (run_recovery.hpp) puts it
// into the database, and find_run_recoveries finds the files that wait for one.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "talus/sessions/logged_sample.hpp"
#include "talus/sessions/run_event.hpp"
#include "talus/sessions/run_record.hpp"
#include "talus/sessions/run_recovery_contents.hpp"
#include "talus/sessions/store_location.hpp"

namespace talus::sessions::detail {

inline constexpr std::string_view kRecoveryFormat = "talus-run-recovery";

/// Where recovery files may go, in order of preference: beside a database file first; for a server, the
/// places after that.
std::vector<std::filesystem::path> recovery_directories(const StoreLocation& database);

/// How a file's header names its database: the file's absolute path, or the server's URI without its
/// password (StoreLocation::display), so that the console finds the files of the database it has open.
std::string recovery_database_name(const StoreLocation& database);
/// The id of the database at `database` as a store last opened it in this process (SessionStore notes it):
/// a file is written when the database no longer answers, so its id is the one read while it did. Empty
/// when no store opened it here.
void note_database_id(const StoreLocation& database, const std::string& id);
std::string noted_database_id(const StoreLocation& database);
/// The start of its files' names: the database file's name, or "clinic-server".
std::string recovery_file_stem(const StoreLocation& database);
inline constexpr std::string_view kRecoveryFileSuffix = ".recovery.jsonl";

/// A recovery file is locked (flock, exclusive) by the run that writes it for as long as it may still add to
/// it, so that an import elsewhere on this computer (the console's Settings, talus-cli db recover) never
/// takes half a run's rows and removes the file under it.
class RecoveryFile {
  public:
    RecoveryFile(RecoveryFile&& other) noexcept;
    RecoveryFile& operator=(RecoveryFile&& other) noexcept;
    RecoveryFile(const RecoveryFile&) = delete;
    RecoveryFile& operator=(const RecoveryFile&) = delete;
    /// Releases the lock.
    ~RecoveryFile();

    /// The first directory of recovery_directories (after `skip` of them) where a new file takes its header
    /// line, or nothing; `why_not` then says what each place answered.
    static std::optional<RecoveryFile> create(const StoreLocation& database, std::int64_t run_id,
                                              std::size_t skip, std::string& why_not);

    const std::filesystem::path& path() const { return path_; }
    /// Which of recovery_directories it is in.
    std::size_t place() const { return place_; }
    /// Appends and fsyncs; false (and nothing half-said: the file is cut back) when the disk refuses.
    bool append(const std::string& lines);
    /// Deletes the file (when everything reached the database after all).
    void remove() const;
    /// Cuts the file back to its header line and fsyncs: the rows it held reached the database after all.
    bool cut_to_header() const;

  private:
    RecoveryFile(std::filesystem::path path, std::size_t place, int lock_fd, std::size_t header_bytes)
        : path_(std::move(path)), place_(place), lock_fd_(lock_fd), header_bytes_(header_bytes) {}
    std::filesystem::path path_;
    std::size_t place_ = 0;
    int lock_fd_ = -1;  // open, and locked, while this lives
    std::size_t header_bytes_ = 0;
};

/// Whether a run on this computer still holds the file's lock (it may add to it).
bool recovery_file_in_use(const std::filesystem::path& file);

/// Appends to a recovery file made before (RecoveryFile::append's rules); false when it cannot.
bool append_to_recovery_file(const std::filesystem::path& file, const std::string& lines);

std::string recovery_header_line(const RunRecoveryHeader& header);
std::string recovery_lines(std::span<const LoggedSample> samples, std::span<const Measurement> measurements,
                           std::span<const RunEvent> events);
std::string recovery_outcome_line(RunOutcome outcome, const std::string& ended_at);

}  // namespace talus::sessions::detail
