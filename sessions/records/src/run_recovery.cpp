#include "talus/sessions/run_recovery.hpp"

#include <algorithm>
#include <fstream>

#include "run_recovery_file.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

RunRecoveryContents read_recovery_file(const std::filesystem::path& file) {
    std::ifstream stream(file);
    if (!stream) {
        throw StoreError(file.string() + ": cannot be read");
    }
    return parse_run_recovery(stream, file.string());
}

bool is_recovery_file_name(const std::string& name, const std::string& stem) {
    const std::string_view suffix = detail::kRecoveryFileSuffix;
    return name.size() > stem.size() + suffix.size() && name.starts_with(stem + ".run-") &&
           name.ends_with(suffix);
}

/// A file of this database's, or nothing: the header names another database (or the file is not one, and
/// its name does not say it is this database's).
std::optional<PendingRecovery> pending_if_ours(const std::filesystem::directory_entry& entry,
                                               const std::string& database, const std::string& stem) {
    const std::string name = entry.path().filename().string();
    if (!name.ends_with(detail::kRecoveryFileSuffix)) {
        return std::nullopt;
    }
    std::error_code error;
    // A symbolic link is not followed: the files are made by this program, never as links.
    if (!entry.is_regular_file(error) || entry.is_symlink(error)) {
        return std::nullopt;
    }
    PendingRecovery pending{
        entry.path(), {}, entry.file_size(error), detail::recovery_file_in_use(entry.path()), {}};
    try {
        std::ifstream stream(entry.path());
        if (!stream) {
            throw StoreError(entry.path().string() + ": cannot be read");
        }
        pending.header = parse_run_recovery_header(stream, entry.path().string());
    } catch (const StoreError& problem) {
        pending.problem = problem.what();
        return is_recovery_file_name(name, stem) ? std::optional(pending) : std::nullopt;
    }
    return pending.header.database == database ? std::optional(pending) : std::nullopt;
}

}  // namespace

RecoveredRows import_run_recovery(SessionStore& store, const std::filesystem::path& file) {
    if (detail::recovery_file_in_use(file)) {
        throw StoreError(
            file.string() +
            ": nothing was imported: a run on this computer is still writing to it (import it once "
            "that run has ended)");
    }
    const RunRecoveryContents contents = read_recovery_file(file);
    RecoveredRows recovered;
    recovered.run_id = contents.header.run_id;
    const std::optional<RunRecord> run = store.run(recovered.run_id);
    if (!run) {
        throw StoreError(file.string() + ": its run " + std::to_string(recovered.run_id) + " is not in " +
                         store.location().display() + " (is this the database it came from?)");
    }
    try {
        store.append(recovered.run_id, contents.samples, contents.measurements, contents.events);
    } catch (const StoreError& error) {
        const std::string what = error.what();
        const bool duplicate =
            what.find("UNIQUE") != std::string::npos || what.find("duplicate key") != std::string::npos;
        throw StoreError(
            file.string() + ": nothing was imported: " + what +
            (duplicate ? " (some of its samples are in the run already: imported before?)" : ""));
    }
    recovered.samples = static_cast<std::int64_t>(contents.samples.size());
    recovered.measurements = static_cast<std::int64_t>(contents.measurements.size());
    recovered.events = static_cast<std::int64_t>(contents.events.size());
    if (contents.outcome && !run->outcome) {
        store.finish_run(recovered.run_id, *contents.outcome,
                         contents.ended_at.empty() ? std::optional<std::string>() : contents.ended_at);
        recovered.outcome = contents.outcome;
    }
    if (store.audits()) {
        store.record_audit(
            {"run_recovered", run->patient_code,
             "run " + std::to_string(recovered.run_id) + ": " + std::to_string(recovered.samples) +
                 " samples, " + std::to_string(recovered.measurements) + " measurements, " +
                 std::to_string(recovered.events) + " events from " + file.filename().string()});
    }
    return recovered;
}

std::vector<PendingRecovery> find_run_recoveries(const StoreLocation& database) {
    const std::string name = detail::recovery_database_name(database);
    const std::string stem = detail::recovery_file_stem(database);
    std::vector<PendingRecovery> found;
    for (const std::filesystem::path& place : detail::recovery_directories(database)) {
        std::error_code error;
        for (std::filesystem::directory_iterator it(place, error), end; !error && it != end;
             it.increment(error)) {
            if (auto pending = pending_if_ours(*it, name, stem)) {
                found.push_back(std::move(*pending));
            }
        }
    }
    // The files' names carry the run and the time they were made.
    std::sort(found.begin(), found.end(), [](const PendingRecovery& a, const PendingRecovery& b) {
        return a.header.created_at != b.header.created_at ? a.header.created_at < b.header.created_at
                                                          : a.file < b.file;
    });
    return found;
}

}  // namespace talus::sessions
