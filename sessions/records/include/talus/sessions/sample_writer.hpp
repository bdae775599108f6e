#pragma once
// Logs a run's samples, feedback and events on a background thread, in batched transactions, without ever
// making the caller wait for the disk: push() appends to an in-memory queue under a lock held only for the
// append (never during I/O). The thread commits whatever is queued at least every flush_interval, so a
// crash or a SIGKILL loses at most the last flush_interval (+ one commit) of samples and never corrupts
// the file (SQLite's WAL journal).
//
// When a commit fails (disk full, file removed, locked) nothing is dropped: the rows are kept in memory and
// retried at every interval, and error() says what went wrong, and where the rows go if the database stays
// unwritable, so that the streamer can stop the run. That place, a recovery file (run_recovery_file.hpp:
// beside the database, else $XDG_RUNTIME_DIR, $TMPDIR or /tmp), is created at the first failure. The rows
// go there when more than max_kept_rows are waiting, or when close() finds the database still refusing;
// from then on everything goes there, so that feedback stays with its samples. recovery() says what went
// where; a recovery file nobody needed in the end is removed. import_run_recovery reads one back.
//
// While rows wait in memory they are also copied to the recovery file as they arrive (fsynced at every
// interval), and the file is cut back to its header once the database has taken them: a process killed
// or a machine that loses power during an outage leaves them there to import, not lost with the memory.
// That starts as soon as a commit is late (spool_after), not only once it failed: a commit that waits for a
// lock or a silent server has its rows, and those pushed meanwhile, copied there while it waits. And no
// commit waits long: past its deadline (options.deadlines, StoreDeadlines::for_run_log) it fails as a
// refusal does, the connection is made again, and the rows are retried.
//
// A row the database refuses for good (a sequence pushed twice) is dropped alone, the rest of its batch
// committed, and error() says so.
//
// On a PostgreSQL server the same holds for a server that goes away mid-run (restarted, network gone): the
// run goes on, its rows wait in memory (rows_waiting()) and are retried every flush_interval on a new
// connection, and arrive when the server is back; a longer outage than max_kept_rows covers goes to the
// recovery file as a full disk does (docs/clinic-database.md).
#include <array>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "talus/sessions/logged_sample.hpp"
#include "talus/sessions/run_event.hpp"
#include "talus/sessions/store_deadlines.hpp"
#include "talus/sessions/store_location.hpp"

namespace talus::sessions {

class SessionStore;
namespace detail {
class RecoveryFile;
}

struct SampleWriterOptions {
    std::chrono::milliseconds flush_interval{50};
    /// Rows (samples, measurements and events) kept in memory while the database refuses them; beyond this
    /// many they go to the recovery file. An hour at 100 Hz, about 90 MB.
    std::size_t max_kept_rows = 360000;
    /// PRAGMA max_page_count for the writer's connection, 0 for none (SessionStore::set_max_page_count).
    std::int64_t max_page_count = 0;
    /// How long the writer's statements may wait for the database before they fail.
    StoreDeadlines deadlines = StoreDeadlines::for_run_log();
    /// A commit still waiting this long is late: its rows, and those pushed while it waits, are copied to
    /// the recovery file, so that a process killed meanwhile loses none of them.
    std::chrono::milliseconds spool_after{200};
};

/// What the writer saved outside the database because the database would not take it.
struct RecoveryReport {
    std::vector<std::filesystem::path> files;  // usually one; another when the first place filled up too
    std::int64_t samples = 0;
    std::int64_t measurements = 0;
    std::int64_t events = 0;
    /// Rows neither in the database nor in a file: every place refused them. Zero unless every disk is full.
    std::int64_t rows_lost = 0;
    bool empty() const { return samples == 0 && measurements == 0 && events == 0 && rows_lost == 0; }
};

class SampleWriter {
  public:
    /// Opens its own connection to the database (file or server) for its thread; throws StoreError when it
    /// cannot.
    SampleWriter(const StoreLocation& database, std::int64_t run_id, SampleWriterOptions options = {});
    /// close()
    ~SampleWriter();
    SampleWriter(const SampleWriter&) = delete;
    SampleWriter& operator=(const SampleWriter&) = delete;

    void push(const LoggedSample& sample);
    void push(const Measurement& measurement);
    void push(const RunEvent& event);

    /// Blocks until everything pushed so far is committed (or a commit failed); false when it failed.
    bool flush();
    /// Flushes and stops the thread (what the database still refuses goes to the recovery file); pushes
    /// after close() are ignored. Idempotent.
    void close();

    /// The last commit failure, cleared by the next successful commit; once rows went to a recovery file it
    /// stays, naming the file.
    std::optional<std::string> error() const;
    std::int64_t samples_committed() const;
    /// Rows (samples, measurements, events) pushed but not yet in the database: what waits for a database
    /// that refuses them, or for a server that is away (in memory; beyond max_kept_rows in the recovery
    /// file).
    std::int64_t rows_waiting() const;
    std::int64_t run_id() const { return run_id_; }
    /// What went to recovery files so far (all of it once close() returned).
    RecoveryReport recovery() const;

  private:
    struct Queue {
        std::vector<LoggedSample> samples;
        std::vector<Measurement> measurements;
        std::vector<RunEvent> events;
        bool empty() const { return samples.empty() && measurements.empty() && events.empty(); }
        std::size_t rows() const { return samples.size() + measurements.size() + events.size(); }
    };
    struct CommitResult {
        bool ok = true;
        std::int64_t samples_committed = 0;
        std::optional<std::string> error;
    };
    void run();
    CommitResult commit(Queue& batch);
    /// After a failed commit whose rows are kept: the error to show, naming where they would go (the
    /// recovery file is made now, so that the streamer's reason for stopping can name it).
    std::string keep_message(const std::string& failure);
    /// Writes the batch to a recovery file (another place when one fills up) and empties it.
    void save_to_recovery(Queue& batch);
    /// On close: the last try, then the recovery file for what is left.
    void finish(Queue& batch);
    /// Copies to the recovery file the rows of `batch` (all waiting) that are not there yet; all of them
    /// again when `intact` is false (rows left it from the middle). Stops copying when the file refuses.
    void mirror(const Queue& batch, bool intact);
    /// The copied rows reached the database (or are about to be written whole): the file goes back to its
    /// header.
    void unmirror();
    /// The recovery file, made now if there is none; false when no place takes one.
    bool ensure_recovery_file();
    /// Called by the store while a commit waits: once it is late, copies the batch it commits and what was
    /// pushed since to the recovery file.
    void spool_while_waiting();
    /// After a commit returned: what arrived while it waited joins the batch. Whether the file still holds
    /// the waiting rows' first rows of each kind (`intact`: the commit left the batch whole); when not,
    /// mirror() writes them again.
    bool take_arrivals(Queue& batch, bool intact);

    /// Also where recovery files go first: beside the database file (recovery_directories).
    StoreLocation location_;
    std::int64_t run_id_;
    SampleWriterOptions options_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable flushed_;
    Queue queue_;
    bool stopping_ = false;
    bool closed_ = false;
    std::uint64_t flush_requests_ = 0;
    std::uint64_t flushes_done_ = 0;
    bool last_flush_ok_ = true;
    std::optional<std::string> error_;
    std::int64_t samples_committed_ = 0;
    std::int64_t rows_kept_ = 0;  // the thread's batch that the database has not taken
    RecoveryReport recovery_;
    // Used by the thread only:
    std::unique_ptr<SessionStore> store_;
    std::unique_ptr<detail::RecoveryFile> recovery_file_;
    bool recovery_file_holds_rows_ = false;
    bool saving_to_recovery_ = false;
    /// How many of the waiting batch's samples, measurements and events (from the front) are copied to the
    /// recovery file; copying stops for good when the file refuses (the rows stay in memory as ever).
    std::array<std::size_t, 3> mirrored_{0, 0, 0};
    bool mirror_refused_ = false;
    std::string first_failure_;
    std::string recovery_unavailable_;
    /// While a commit runs: its batch (read only), when it started, and what was taken from the queue
    /// meanwhile (copied to the file behind the batch: `arrivals_mirrored_` of each kind).
    const Queue* committing_ = nullptr;
    std::chrono::steady_clock::time_point commit_started_{};
    std::chrono::steady_clock::time_point last_spool_{};
    Queue arrivals_;
    std::array<std::size_t, 3> arrivals_mirrored_{0, 0, 0};
    std::thread thread_;
};

}  // namespace talus::sessions
