#pragma once
// One run's life in the store, in one place for every caller (the console, talus-cli run): the run opened
// with its frozen plan and profile, its samples, measurements and events logged by a SampleWriter on its
// own connection, and the run closed with its outcome once the writer has committed everything it can.
//
// A recorder destroyed without finish() (an exception, a crash of the caller) closes its writer, so every
// sample already pushed is kept, and leaves the run without an outcome: the store shows it as interrupted,
// which is the truth.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "talus/sessions/run_record.hpp"
#include "talus/sessions/sample_writer.hpp"

namespace talus::sessions {

class SessionStore;

/// What finish() kept.
struct RecordedRun {
    std::int64_t run_id = 0;
    RunOutcome outcome = RunOutcome::kCompleted;
    std::int64_t samples_kept = 0;
    /// Why the log is incomplete (a commit that failed, an outcome that could not be written); empty when
    /// everything pushed was committed and the run closed.
    std::optional<std::string> log_problem;
};

class RunRecorder {
  public:
    /// Opens the run in the store and the writer on the store's file. Throws StoreError; when the writer
    /// cannot be opened, the run is closed as stopped with an event that says why.
    RunRecorder(SessionStore& store, const NewRun& run, SampleWriterOptions writer_options = {});
    ~RunRecorder();
    RunRecorder(const RunRecorder&) = delete;
    RunRecorder& operator=(const RunRecorder&) = delete;

    const RunRecord& run() const { return run_; }
    /// What the streamer pushes to; valid until finish().
    SampleWriter& writer() { return *writer_; }

    /// Flushes and closes the writer, then closes the run with its outcome. Never throws: what could not be
    /// written is in the result's log_problem. Once only; a second call returns the first result.
    RecordedRun finish(RunOutcome outcome);
    bool finished() const { return result_.has_value(); }

  private:
    SessionStore& store_;
    RunRecord run_;
    std::unique_ptr<SampleWriter> writer_;
    std::optional<RecordedRun> result_;
};

}  // namespace talus::sessions
