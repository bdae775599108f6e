#include "talus/clinic/waiting_run_log.hpp"

#include <filesystem>
#include <system_error>

namespace talus::clinic {

WaitingRunLog::Blocker WaitingRunLog::blocker() const {
    if (!file.problem.empty()) {
        return Blocker::kUnreadable;
    }
    if (file.in_use) {
        return Blocker::kStillWritten;
    }
    if (run_is_playing) {
        return Blocker::kRunPlaying;
    }
    return run ? Blocker::kNone : Blocker::kRunNotHere;
}

std::string WaitingRunLog::why_not_importable() const {
    const std::string run_id = std::to_string(file.header.run_id);
    switch (blocker()) {
        case Blocker::kNone:
            return {};
        case Blocker::kUnreadable:
            return file.problem;
        case Blocker::kStillWritten:
            return "a run on this computer is still writing to it";
        case Blocker::kRunPlaying:
            return "its run " + run_id + " is playing now and may still add to it";
        case Blocker::kRunNotHere:
            return "its run " + run_id + " is not in this database";
    }
    return {};
}

std::vector<WaitingRunLog> waiting_run_logs(const sessions::SessionStore& store,
                                            std::optional<std::int64_t> run_in_progress) {
    std::vector<WaitingRunLog> logs;
    for (sessions::PendingRecovery& pending : sessions::find_run_recoveries(store.location())) {
        WaitingRunLog log{std::move(pending), std::nullopt, false};
        if (log.file.problem.empty()) {
            log.run = store.run(log.file.header.run_id);
            log.run_is_playing = run_in_progress == log.file.header.run_id;
        }
        logs.push_back(std::move(log));
    }
    return logs;
}

ImportedRunLog import_waiting_run_log(sessions::SessionStore& store, const WaitingRunLog& log) {
    if (const std::string why = log.why_not_importable(); !why.empty()) {
        throw sessions::StoreError(log.file.file.string() + ": nothing was imported: " + why);
    }
    ImportedRunLog imported{sessions::import_run_recovery(store, log.file.file), {}};
    std::error_code error;
    if (!std::filesystem::remove(log.file.file, error) && error) {
        imported.file_not_removed = log.file.file.string() + " could not be removed (" + error.message() +
                                    "): its rows are in the database; delete it by hand";
    }
    return imported;
}

RunLogImportAttempt try_import_waiting_run_log(sessions::SessionStore& store, WaitingRunLog log) {
    RunLogImportAttempt attempt{std::move(log), std::nullopt, {}};
    try {
        attempt.imported = import_waiting_run_log(store, attempt.log);
    } catch (const std::exception& error) {
        attempt.refusal = error.what();
    }
    return attempt;
}

std::vector<RunLogImportAttempt> import_waiting_run_logs(sessions::SessionStore& store,
                                                         std::optional<std::int64_t> run_in_progress) {
    std::vector<RunLogImportAttempt> attempts;
    for (WaitingRunLog& log : waiting_run_logs(store, run_in_progress)) {
        attempts.push_back(try_import_waiting_run_log(store, std::move(log)));
    }
    return attempts;
}

}  // namespace talus::clinic
