#pragma once
// Logs a run's samples, feedback and events on a background thread, in batched transactions, without ever
// making the caller wait for the disk: push() appends to an in-memory queue under a lock held only for the
// append (never during I/O). The thread commits whatever is queued at least every flush_interval, so a
// crash or a SIGKILL loses at most the last flush_interval (+ one commit) of samples and never corrupts
// the file (SQLite's WAL journal).
//
// When a commit fails (disk full, file removed) nothing is dropped: the batch stays queued, is retried at
// the next interval, and error() says what went wrong so the streamer can stop the run. A row the database
// refuses for good (a sequence pushed twice) is dropped alone, the rest of its batch committed, and
// error() says so.
#include <chrono>
#include <condition_variable>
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

namespace talus::sessions {

class SessionStore;

struct SampleWriterOptions {
    std::chrono::milliseconds flush_interval{50};
};

class SampleWriter {
  public:
    /// Opens its own connection to the database file for its thread; throws StoreError when it cannot.
    SampleWriter(const std::filesystem::path& database, std::int64_t run_id,
                 SampleWriterOptions options = {});
    /// close()
    ~SampleWriter();
    SampleWriter(const SampleWriter&) = delete;
    SampleWriter& operator=(const SampleWriter&) = delete;

    void push(const LoggedSample& sample);
    void push(const Measurement& measurement);
    void push(const RunEvent& event);

    /// Blocks until everything pushed so far is committed (or a commit failed); false when it failed.
    bool flush();
    /// Flushes and stops the thread; pushes after close() are ignored. Idempotent.
    void close();

    /// The last commit failure, cleared by the next successful commit.
    std::optional<std::string> error() const;
    std::int64_t samples_committed() const;
    std::int64_t run_id() const { return run_id_; }

  private:
    struct Queue {
        std::vector<LoggedSample> samples;
        std::vector<Measurement> measurements;
        std::vector<RunEvent> events;
        bool empty() const { return samples.empty() && measurements.empty() && events.empty(); }
    };
    void run();
    bool commit(Queue& batch);

    std::int64_t run_id_;
    SampleWriterOptions options_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable flushed_;
    Queue queue_;
    Queue retry_;  // a batch whose commit failed, owned by the thread
    bool stopping_ = false;
    bool closed_ = false;
    std::uint64_t flush_requests_ = 0;
    std::uint64_t flushes_done_ = 0;
    bool last_flush_ok_ = true;
    std::optional<std::string> error_;
    std::int64_t samples_committed_ = 0;
    std::unique_ptr<SessionStore> store_;  // used by the thread only
    std::thread thread_;
};

}  // namespace talus::sessions
