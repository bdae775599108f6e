#include "talus/clinic/waiting_run_log.hpp"

#include <filesystem>
#include <system_error>

namespace talus::clinic {

std::string WaitingRunLog::why_not_importable() const {
    if (!file.problem.empty()) {
        return file.problem;
    }
    if (file.in_use) {
        return "a run on this computer is still writing to it";
    }
    if (run_is_playing) {
        return "its run " + std::to_string(file.header.run_id) + " is playing now and may still add to it";
    }
    if (!run) {
        return "its run " + std::to_string(file.header.run_id) + " is not in this database";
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

std::vector<RunLogImportAttempt> import_waiting_run_logs(sessions::SessionStore& store,
                                                         std::optional<std::int64_t> run_in_progress) {
    std::vector<RunLogImportAttempt> attempts;
    for (WaitingRunLog& log : waiting_run_logs(store, run_in_progress)) {
        RunLogImportAttempt attempt{std::move(log), std::nullopt, {}};
        try {
            attempt.imported = import_waiting_run_log(store, attempt.log);
        } catch (const std::exception& error) {
            attempt.refusal = error.what();
        }
        attempts.push_back(std::move(attempt));
    }
    return attempts;
}

}  // namespace talus::clinic
