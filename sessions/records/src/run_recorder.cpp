#include "talus/sessions/run_recorder.hpp"

#include <algorithm>
#include <exception>

#include "run_recovery_file.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/run_event_code.hpp"
#include "talus/sessions/run_log_space.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

/// A jog has no length of its own: its log is sized for this long at a jog's rate.
constexpr std::int64_t kJogLogBudgetSamples = 30 * 60 * 100;

std::int64_t samples_to_log(const NewRun& run) {
    if (run.kind == RunKind::kJog) {
        return kJogLogBudgetSamples;
    }
    try {
        return samples_to_log(parse_plan(run.plan_json));
    } catch (const std::exception& error) {
        throw StoreError(std::string("not started: the run's frozen plan cannot be read to size its log (") +
                         error.what() + ")");
    }
}

/// The samples the run will log; throws StoreError when its disk cannot hold them. Nothing is written.
std::int64_t check_log_space(const SessionStore& store, const NewRun& run) {
    const std::int64_t samples = samples_to_log(run);
    if (!store.location().is_file()) {
        return samples;  // a server's disk is the server's to watch
    }
    const LogSpace space = log_space_for(store.file(), samples);
    if (!space.enough()) {
        throw StoreError(
            "not started: the disk of " + store.file().string() + " has " + describe_bytes(space.free_bytes) +
            " free and this run's log needs about " + describe_bytes(space.needed_bytes) + " (" +
            std::to_string(samples) +
            " samples); nothing was written. Free some space, or use a database on another disk");
    }
    return samples;
}

std::string counted(std::int64_t count, const char* one, const char* many) {
    return std::to_string(count) + " " + (count == 1 ? one : many);
}

std::string describe_recovery(const RecoveryReport& recovery, const std::optional<std::string>& writer_error,
                              const std::filesystem::path& database) {
    std::string text = "the database did not take the whole run log";
    if (writer_error) {
        text += " (" + *writer_error + ")";
    }
    if (!recovery.files.empty()) {
        text += ": " + counted(recovery.samples, "sample", "samples") + ", " +
                counted(recovery.measurements, "measurement", "measurements") + " and " +
                counted(recovery.events, "event", "events") + " were saved to";
        for (const std::filesystem::path& file : recovery.files) {
            text += " " + file.string();
        }
        text += " instead; import them with: talus-cli db recover " + recovery.files.front().string() +
                " --db " + database.string();
    }
    if (recovery.rows_lost > 0) {
        text += "; " + counted(recovery.rows_lost, "row", "rows") + " could not be saved anywhere";
    }
    return text;
}

}  // namespace

RunRecorder::RunRecorder(SessionStore& store, const NewRun& run, SampleWriterOptions writer_options)
    : store_(store) {
    const std::int64_t expected_samples = check_log_space(store, run);
    run_ = store.begin_run(run);
    // A sample and its measurement per setpoint, and the events: what a run this long can leave waiting.
    writer_options.max_kept_rows =
        std::min(writer_options.max_kept_rows, static_cast<std::size_t>(2 * expected_samples + 1000));
    try {
        writer_ = std::make_unique<SampleWriter>(store.location(), run_.id, writer_options);
    } catch (const std::exception& error) {
        // The run was opened but nothing can be logged for it, so it never starts: say why in the run
        // itself and close it, rather than leave it looking like a run the program died in.
        store_.add_event(
            run_.id, RunEvent{0.0,
                              EventKind::kNote,
                              std::string("not started: the run log cannot be opened (") + error.what() + ")",
                              std::string(event_code::kNotStartedLogUnavailable),
                              {{"error", error.what()}}});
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
    writer_->flush();
    writer_->close();  // what the database still refuses goes to a recovery file now
    const RecoveryReport recovery = writer_->recovery();
    const std::optional<std::string> writer_error = writer_->error();
    std::vector<std::string> problems;
    if (!recovery.empty()) {
        problems.push_back(describe_recovery(recovery, writer_error, store_.file()));
    } else if (writer_error) {
        problems.push_back(*writer_error);
    }
    result.recovery_files = recovery.files;
    result.samples_recovered = recovery.samples;
    try {
        store_.finish_run(run_.id, outcome);
    } catch (const std::exception& error) {
        // The outcome goes where the rows went, so that the file says how the run ended.
        const std::string line = detail::recovery_outcome_line(outcome, utc_now_iso8601());
        bool saved = !result.recovery_files.empty() &&
                     detail::append_to_recovery_file(result.recovery_files.back(), line);
        if (!saved) {
            std::string why_not;
            if (auto file = detail::RecoveryFile::create(store_.location(), run_.id, 0, why_not);
                file && file->append(line)) {
                result.recovery_files.push_back(file->path());
                saved = true;
            }
        }
        problems.push_back(std::string("the run could not be closed in the database (") + error.what() + ")" +
                           (saved ? "; its outcome was saved to " + result.recovery_files.back().string()
                                  : "; its outcome could not be saved anywhere"));
    }
    try {
        result.samples_kept = store_.sample_count(run_.id);
    } catch (const std::exception& error) {
        problems.push_back(std::string("the samples kept cannot be counted (") + error.what() + ")");
    }
    if (!problems.empty()) {
        std::string joined;
        for (const std::string& problem : problems) {
            joined += (joined.empty() ? "" : "; ") + problem;
        }
        result.log_problem = joined;
    }
    result_ = result;
    return result;
}

}  // namespace talus::sessions
