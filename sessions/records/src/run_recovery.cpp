#include "talus/sessions/run_recovery.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "run_recovery_file.hpp"
#include "run_recovery_overlap.hpp"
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

/// The header of a file found lying about: its first line only, and at most kLongestHeaderLine of it (a
/// file in /tmp may be anyone's, as long as anyone likes).
constexpr std::size_t kLongestHeaderLine = 64 * 1024;

RunRecoveryHeader read_found_header(const std::filesystem::path& file) {
    std::ifstream stream(file, std::ios::binary);
    if (!stream) {
        throw StoreError(file.string() + ": cannot be read");
    }
    std::string first(kLongestHeaderLine, '\0');
    stream.read(first.data(), static_cast<std::streamsize>(first.size()));
    first.resize(static_cast<std::size_t>(stream.gcount()));
    const std::size_t end = first.find('\n');
    if (end == std::string::npos && first.size() == kLongestHeaderLine) {
        throw StoreError(file.string() + " line 1: longer than " + std::to_string(kLongestHeaderLine) +
                         " bytes, not a recovery file's header");
    }
    std::istringstream line(first.substr(0, end));
    return parse_run_recovery_header(line, file.string());
}

/// Why a file found cannot be this account's recovery file, or "". The program makes them owner-only;
/// one another account could write (in /tmp anyone can make a file named like ours) may hold anything.
std::string foreign_file_problem(const std::filesystem::path& file) {
    struct stat status {};
    if (::lstat(file.c_str(), &status) != 0) {
        return file.string() + ": cannot be read";
    }
    if (status.st_uid != ::geteuid()) {
        return file.string() + ": belongs to another account, so this program did not make it; not imported";
    }
    if ((status.st_mode & (S_IWGRP | S_IWOTH)) != 0) {
        return file.string() +
               ": others may write to it, so what it holds may not be the run's; not imported";
    }
    return {};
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
    if (entry.is_symlink(error) || !entry.is_regular_file(error)) {
        return std::nullopt;
    }
    PendingRecovery pending{
        entry.path(), {}, entry.file_size(error), false, foreign_file_problem(entry.path())};
    if (!pending.problem.empty()) {
        return is_recovery_file_name(name, stem) ? std::optional(pending) : std::nullopt;
    }
    pending.in_use = detail::recovery_file_in_use(entry.path());
    try {
        pending.header = read_found_header(entry.path());
    } catch (const StoreError& problem) {
        pending.problem = problem.what();
        return is_recovery_file_name(name, stem) ? std::optional(pending) : std::nullopt;
    }
    return pending.header.database == database ? std::optional(pending) : std::nullopt;
}

std::string quoted_or_none(const std::string& text) {
    return text.empty() ? std::string("(none)") : "'" + text + "'";
}

/// A file names the database it was written for by its id; one of a version before ids, by its path or
/// URI only, and it is then imported only into the database of that name (and, see below, only into a run
/// that is still open).
void refuse_another_database(const SessionStore& store, const std::filesystem::path& file,
                             const RunRecoveryHeader& header) {
    if (!header.database_id.empty()) {
        if (header.database_id != store.database_id()) {
            throw StoreError(file.string() + ": nothing was imported: it was written for the database " +
                             header.database_id + " (" + quoted_or_none(header.database) + "), and " +
                             store.location().display() + " is the database " + store.database_id() +
                             " (a file is imported only into the database it was written for)");
        }
        return;
    }
    const std::string here = detail::recovery_database_name(store.location());
    if (header.database != here) {
        throw StoreError(file.string() + ": nothing was imported: it was written by an older talus for " +
                         quoted_or_none(header.database) +
                         " and names no database id, so it is imported only "
                         "into that database, and this is " +
                         here);
    }
}

/// A run's file is made while the run plays: one made before the run started, or after it was closed, is
/// not its record.
void refuse_outside_the_run(const std::filesystem::path& file, const RunRecoveryHeader& header,
                            const RunRecord& run) {
    if (header.created_at.empty()) {
        return;
    }
    if (header.created_at < run.started_at) {
        throw StoreError(file.string() + ": nothing was imported: it was made at " + header.created_at +
                         ", before its run " + std::to_string(run.id) + " started (" + run.started_at +
                         "): it is not that run's record");
    }
    if (run.ended_at && header.created_at > *run.ended_at) {
        throw StoreError(file.string() + ": nothing was imported: it was made at " + header.created_at +
                         ", after its run " + std::to_string(run.id) + " was closed (" + *run.ended_at +
                         "): it is not that run's record");
    }
}

/// A run closed in the database (its outcome recorded) may still lack rows a file kept (the disk was full
/// during the run, and had room again for its end): the file may add them, and change nothing recorded.
void refuse_changes_to_a_closed_run(const std::filesystem::path& file, const RunRecoveryContents& contents,
                                    const RunRecord& run, const RecoveryOverlap& overlap) {
    const std::string closed = "its run " + std::to_string(run.id) + " was closed (" +
                               std::string(outcome_name(*run.outcome)) +
                               ") and the file may only add what it "
                               "lacks, ";
    if (contents.header.database_id.empty()) {
        throw StoreError(file.string() + ": nothing was imported: " + closed +
                         "but a file of an older talus (no database id) is imported only into a run that is "
                         "still open");
    }
    if (contents.outcome && *contents.outcome != *run.outcome) {
        throw StoreError(file.string() + ": nothing was imported: " + closed + "and the file says it ended " +
                         std::string(outcome_name(*contents.outcome)));
    }
    if (overlap.first_overwritten) {
        throw StoreError(file.string() + ": nothing was imported: " + closed +
                         "and the file would write over " + "the measured values of sample " +
                         std::to_string(*overlap.first_overwritten));
    }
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
    refuse_another_database(store, file, contents.header);
    RecoveredRows recovered;
    recovered.run_id = contents.header.run_id;
    const std::optional<RunRecord> run = store.run(recovered.run_id);
    if (!run) {
        throw StoreError(file.string() + ": its run " + std::to_string(recovered.run_id) + " is not in " +
                         store.location().display() + " (is this the database it came from?)");
    }
    refuse_outside_the_run(file, contents.header, *run);
    const RecoveryOverlap overlap = overlap_with_run(store, contents);
    if (overlap.conflict) {
        throw StoreError(file.string() + ": nothing was imported: " + *overlap.conflict);
    }
    if (run->outcome) {
        refuse_changes_to_a_closed_run(file, contents, *run, overlap);
    }
    const RunRecoveryContents& lacking = overlap.lacking;
    try {
        store.append(recovered.run_id, lacking.samples, lacking.measurements, lacking.events);
    } catch (const StoreError& error) {
        const std::string what = error.what();
        const bool duplicate =
            what.find("UNIQUE") != std::string::npos || what.find("duplicate key") != std::string::npos;
        throw StoreError(
            file.string() + ": nothing was imported: " + what +
            (duplicate ? " (some of its samples reached the run while this import ran: another console "
                         "importing it?)"
                       : ""));
    }
    recovered.samples = static_cast<std::int64_t>(lacking.samples.size());
    recovered.measurements = static_cast<std::int64_t>(lacking.measurements.size());
    recovered.events = static_cast<std::int64_t>(lacking.events.size());
    recovered.samples_there = overlap.samples_there;
    recovered.measurements_there = overlap.measurements_there;
    recovered.events_there = overlap.events_there;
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
                 std::to_string(recovered.events) + " events from " + file.filename().string() +
                 (overlap.samples_there + overlap.measurements_there + overlap.events_there > 0
                      ? " (" + std::to_string(overlap.samples_there) + " samples, " +
                            std::to_string(overlap.measurements_there) + " measurements and " +
                            std::to_string(overlap.events_there) + " events were there already)"
                      : "")});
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
