#pragma once
// Records-store fixtures: a store with one patient and one begun (or finished) run, logged samples built
// from a real trajectory, and databases damaged or left at an old schema version on purpose.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "talus/sessions/logged_sample.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::testing {

struct StoreWithRun {
    sessions::SessionStore store;
    sessions::Patient patient;
    sessions::RunRecord run;
};

StoreWithRun store_with_run(const sessions::StoreLocation& location,
                            const std::string& patient_code = "P-001");
/// A database with patient `patient_code` and one completed run of `sample_count` samples of a real
/// trajectory, every other one measured exactly where it was commanded, and one note event at 1 s (what
/// the CLI's runs, replay and db commands read); returns the run's id. The store is closed on return.
std::int64_t database_with_finished_run(const sessions::StoreLocation& location,
                                        const std::string& patient_code, std::size_t sample_count);
/// A seal for the records' own tests (the program's, with SHA-256, is clinic::seal_audit_trail): entry
/// hashes and account digests that differ when what they cover differs.
sessions::AuditSeal test_audit_seal();
/// Runs SQL on the file through a connection of its own (to build what an older or broken talus left).
void execute_sql(const std::filesystem::path& file, const std::string& sql);
/// The file's bytes, to show that something left it unchanged.
std::string file_bytes(const std::filesystem::path& file);
/// Writes a page of garbage over a leaf page in the middle of `table` (found with the dbstat table) and
/// returns its page number. The file must be closed by every connection (its WAL checkpointed).
std::int64_t corrupt_a_page_of(const std::filesystem::path& file, const std::string& table);
/// A file at schema version `version`, made by migrations 1..version as the talus of that version did.
void database_at_version(const std::filesystem::path& file, int version);

/// PRAGMA page_count of the file: a writer limited to it cannot grow the file at all.
std::int64_t page_count(const std::filesystem::path& file);
/// Fills the free space of the file's samples and events tables with a run of its own (a copy of the
/// newest run's row, with the smallest samples and events there are) until not one more fits, and returns
/// the file's page count then. A writer limited to it finds no room for a single row, however few its
/// first commit holds (a database only limited in size still takes a small first batch into the free
/// space of a page: a test that counts on refusal must not depend on when the writer commits).
struct FilledDatabase {
    std::int64_t page_count = 0;
    std::int64_t filler_run_id = 0;
};
FilledDatabase fill_to_the_last_page(const std::filesystem::path& file);
/// Deletes the filler run and its rows: the file has room again, and lists no run the test did not make.
void remove_filler(const std::filesystem::path& file, const FilledDatabase& filled);
/// Every ".recovery.jsonl" path a message names.
std::vector<std::filesystem::path> recovery_files_named_in(const std::string& message);
/// The "sample" lines of a recovery file.
std::int64_t samples_in_recovery_file(const std::filesystem::path& file);
/// A recovery file for `run_id` of the database file, as a run leaves it when its database is full: a
/// SampleWriter that may not grow the file pushes `sample_count` samples and closes. Throws when no single
/// file holds them.
std::filesystem::path recovery_file_of_a_full_database(const std::filesystem::path& database,
                                                       std::int64_t run_id, std::size_t sample_count);

/// count samples of a short dorsiflexion trajectory, every other one with measured lengths and a device
/// report (and angles when with_measured_angles).
std::vector<sessions::LoggedSample> logged_samples(std::size_t count, bool with_measured_angles = false);

}  // namespace talus::testing
