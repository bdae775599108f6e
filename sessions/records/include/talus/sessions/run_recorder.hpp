#pragma once
// One run's life in the store, in one place for every caller (the console, talus-cli run): the run opened
// with its frozen plan and profile, its samples, measurements and events logged by a SampleWriter on its
// own connection, and the run closed with its outcome once the writer has committed everything it can.
//
// Before anything is written, the recorder asks whether the database's disk can hold the run's log
// (run_log_space.hpp) and refuses to start the run when it cannot. When the database stops taking the log
// during the run anyway (another program filled the disk), the writer keeps the rows and finish() saves
// what the database still refuses, and the outcome if the run cannot be closed, in a recovery file named in
// the result (import_run_recovery reads it back).
//
// A recorder destroyed without finish() (an exception, a crash of the caller) closes its writer, so every
// sample already pushed is kept, and leaves the run without an outcome: the store shows it as interrupted,
// which is the truth.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "talus/sessions/run_record.hpp"
#include "talus/sessions/sample_writer.hpp"

namespace talus::sessions {

class SessionStore;

/// What finish() kept.
struct RecordedRun {
    std::int64_t run_id = 0;
    RunOutcome outcome = RunOutcome::kCompleted;
    /// Samples in the database.
    std::int64_t samples_kept = 0;
    /// Why the log in the database is incomplete (a commit that failed, an outcome that could not be
    /// written) and where the rest went; empty when everything pushed was committed and the run closed.
    std::optional<std::string> log_problem;
    /// Files holding what the database would not take (samples, measurements, events, the outcome).
    std::vector<std::filesystem::path> recovery_files;
    std::int64_t samples_recovered = 0;  // samples in those files
};

class RunRecorder {
  public:
    /// Checks that the database's disk can hold the log of the run's frozen plan, then opens the run in the
    /// store and the writer on the store's file. Throws StoreError: when the disk is too full (naming the
    /// free space and the need; nothing is written); when the writer cannot be opened, after closing the run
    /// as stopped with an event that says why.
    RunRecorder(SessionStore& store, const NewRun& run, SampleWriterOptions writer_options = {});
    ~RunRecorder();
    RunRecorder(const RunRecorder&) = delete;
    RunRecorder& operator=(const RunRecorder&) = delete;

    const RunRecord& run() const { return run_; }
    /// What the streamer pushes to; valid until finish().
    SampleWriter& writer() { return *writer_; }
    const SampleWriter& writer() const { return *writer_; }

    /// Flushes and closes the writer, then closes the run with its outcome. Never throws: what could not be
    /// written is in the result's log_problem and recovery_files. Once only; a second call returns the first
    /// result.
    RecordedRun finish(RunOutcome outcome);
    bool finished() const { return result_.has_value(); }

  private:
    SessionStore& store_;
    RunRecord run_;
    std::unique_ptr<SampleWriter> writer_;
    std::optional<RecordedRun> result_;
};

}  // namespace talus::sessions
