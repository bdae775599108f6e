#include "talus/sessions/run_recorder.hpp"

#include <exception>

#include "talus/sessions/session_store.hpp"

namespace talus::sessions {

RunRecorder::RunRecorder(SessionStore& store, const NewRun& run, SampleWriterOptions writer_options)
    : store_(store), run_(store.begin_run(run)) {
    try {
        writer_ = std::make_unique<SampleWriter>(store.file(), run_.id, writer_options);
    } catch (const std::exception& error) {
        // The run was opened but nothing can be logged for it, so it never starts: say why in the run
        // itself and close it, rather than leave it looking like a run the program died in.
        store_.add_event(run_.id, RunEvent{0.0, EventKind::kNote,
                                           std::string("not started: the run log cannot be opened (") +
                                               error.what() + ")"});
        store_.finish_run(run_.id, RunOutcome::kStopped);
        throw;
    }
}

RunRecorder::~RunRecorder() {
    if (writer_) {
        writer_->close();
    }
}

RecordedRun RunRecorder::finish(RunOutcome outcome) {
    if (result_) {
        return *result_;
    }
    RecordedRun result;
    result.run_id = run_.id;
    result.outcome = outcome;
    if (!writer_->flush()) {
        result.log_problem = writer_->error().value_or("a commit of the run log failed");
    }
    writer_->close();
    try {
        store_.finish_run(run_.id, outcome);
        result.samples_kept = store_.sample_count(run_.id);
    } catch (const std::exception& error) {
        result.log_problem = error.what();
    }
    result_ = result;
    return result;
}

}  // namespace talus::sessions
