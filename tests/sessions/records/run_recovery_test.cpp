// Recovery files as values and as files waiting for their database: what parse_run_recovery reads it
// writes back the same, it refuses what no run logged (infinite times, out-of-range counters), and
// find_run_recoveries lists the files of the database it is asked about and no other's.
#include "talus/sessions/run_recovery.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "run_recovery_file.hpp"
#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/sample_writer.hpp"

namespace talus::sessions {
namespace {

RunRecoveryContents contents_of_a_short_run() {
    RunRecoveryContents contents;
    contents.header = {7, "/clinic/talus.sqlite", "2026-12-17T23:00:00Z", ""};
    contents.samples = testing::logged_samples(40, true);
    contents.measurements.push_back(
        Measurement{3, Eigen::Vector3d(0.25, 0.26, 0.27), std::nullopt, DeviceReport{1.5, "moving", 4}});
    contents.events.push_back(RunEvent{
        0.75, EventKind::kStop, "the run log cannot be written", "stopped_log_failure", {{"error", "x"}}});
    contents.outcome = RunOutcome::kStopped;
    contents.ended_at = "2026-12-17T23:01:00Z";
    return contents;
}

RunRecoveryContents parsed(const std::string& text) {
    std::istringstream stream(text);
    return parse_run_recovery(stream, "run.recovery.jsonl");
}

std::string refusal_of(const std::string& text) {
    try {
        parsed(text);
    } catch (const StoreError& error) {
        return error.what();
    }
    return "(read without complaint)";
}

const std::string kHeader =
    "{\"format\": \"talus-run-recovery\", \"version\": 1, \"run_id\": 7, \"database\": "
    "\"/clinic/talus.sqlite\"}\n";

std::string sample_line(const std::string& replace_from, const std::string& replace_to) {
    std::string line =
        "{\"sample\": {\"sequence\": 0, \"t_s\": 0.5, \"exercise\": 0, \"repetition\": 0, \"phase\": 1, "
        "\"angles_rad\": [0, 0, 0], \"angular_velocity_rad_s\": [0, 0, 0], \"lengths_m\": [0.3, 0.3, 0.3], "
        "\"leg_speeds_m_s\": [0, 0, 0], \"device\": {\"time_s\": 0.5, \"state\": \"moving\", \"fault_bits\": "
        "0}}}\n";
    const auto at = line.find(replace_from);
    if (at != std::string::npos) {
        line.replace(at, replace_from.size(), replace_to);
    }
    return line;
}

TEST(RunRecoveryContents, WhatIsReadIsWrittenBackLineForLine) {
    const RunRecoveryContents contents = contents_of_a_short_run();
    const std::string text = run_recovery_text(contents);
    const RunRecoveryContents read = parsed(text);
    EXPECT_EQ(read.header, contents.header);
    ASSERT_EQ(read.samples.size(), contents.samples.size());
    EXPECT_EQ(read.samples[5].commanded.angles_rad, contents.samples[5].commanded.angles_rad);
    EXPECT_EQ(read.samples[4].measured_angles_rad, contents.samples[4].measured_angles_rad);
    EXPECT_EQ(read.samples[4].device, contents.samples[4].device);
    EXPECT_EQ(read.events, contents.events);
    EXPECT_EQ(read.outcome, contents.outcome);
    EXPECT_EQ(read.ended_at, contents.ended_at);
    EXPECT_EQ(run_recovery_text(read), text);
}

TEST(RunRecoveryContents, AValueNoRunLoggedIsRefusedNamingTheLineAndTheField) {
    EXPECT_NE(
        refusal_of(kHeader + sample_line("\"t_s\": 0.5", "\"t_s\": 1e999")).find("line 2: not valid JSON"),
        std::string::npos);
    EXPECT_NE(refusal_of(kHeader + sample_line("[0.3, 0.3, 0.3]", "[0.3, -1e400, 0.3]"))
                  .find("line 2: not valid JSON"),
              std::string::npos);
    EXPECT_NE(refusal_of(kHeader + sample_line("\"fault_bits\": 0", "\"fault_bits\": 4294967296"))
                  .find("'fault_bits' 4294967296 is out of range"),
              std::string::npos);
    EXPECT_NE(refusal_of(kHeader + sample_line("\"fault_bits\": 0", "\"fault_bits\": -1"))
                  .find("'fault_bits' -1 is out of range"),
              std::string::npos);
    EXPECT_NE(refusal_of(kHeader + sample_line("\"exercise\": 0", "\"exercise\": 3000000000"))
                  .find("'exercise' 3000000000 is out of range"),
              std::string::npos);
    EXPECT_NE(refusal_of(kHeader + sample_line("\"sequence\": 0", "\"sequence\": 18446744073709551615"))
                  .find("'sequence' 18446744073709551615 is out of range"),
              std::string::npos);
    EXPECT_NE(
        refusal_of(kHeader + sample_line("\"phase\": 1", "\"phase\": 9")).find("'phase' 9 is out of range"),
        std::string::npos);
    EXPECT_NE(refusal_of("{\"format\": \"talus-run-recovery\", \"version\": 1, \"run_id\": 0}\n")
                  .find("line 1: 'run_id' 0 is out of range"),
              std::string::npos);
    EXPECT_NE(refusal_of("{\"format\": \"talus-run-recovery\"}\n").find("version (none) is not known"),
              std::string::npos);
    EXPECT_NE(refusal_of("").find("empty"), std::string::npos);
    // A good line after a bad one is never reached: the first wrong line is the one named.
    EXPECT_NE(refusal_of(kHeader + "[1]\n" + sample_line("", "")).find("line 2: not a JSON object"),
              std::string::npos);
}

TEST(RunRecoveryContents, AKeyTwiceAnAbsurdValueOrAnEndlessLineIsRefusedNamingIt) {
    // The key given twice would read as its last value: the line says two things.
    EXPECT_NE(refusal_of(kHeader + sample_line("\"t_s\": 0.5", "\"t_s\": 0.5, \"t_s\": 99"))
                  .find("line 2: the key 't_s' is given twice in one object"),
              std::string::npos);
    EXPECT_NE(refusal_of("{\"format\": \"talus-run-recovery\", \"version\": 1, \"run_id\": 7, \"run_id\": "
                         "8}\n")
                  .find("line 1: the key 'run_id' is given twice"),
              std::string::npos);
    EXPECT_NE(refusal_of(kHeader + sample_line("\"t_s\": 0.5", "\"t_s\": -1e300"))
                  .find("line 2: 't_s' -1e+300 is out of range (0 to 86400)"),
              std::string::npos);
    EXPECT_NE(refusal_of(kHeader + sample_line("[0.3, 0.3, 0.3]", "[0.3, 1e300, 0.3]"))
                  .find("line 2: 'lengths_m' [1] 1e+300 is out of range (0 to 2)"),
              std::string::npos);
    EXPECT_NE(refusal_of(kHeader + sample_line("\"time_s\": 0.5", "\"time_s\": -3"))
                  .find("'time_s' -3 is out of range"),
              std::string::npos);
    const std::string event = "{\"event\": {\"t_s\": 1, \"kind\": \"note\", \"message\": \"";
    EXPECT_NE(refusal_of(kHeader + event + std::string(20 * 1024, 'x') + "\"}}\n")
                  .find("line 2: 'message' is 20480 bytes long, more than 16384"),
              std::string::npos);
    // A line past any a run writes is refused before it is read whole (a 300 MB message is never held).
    EXPECT_NE(refusal_of(kHeader + event + std::string(300 * 1024, 'x') + "\"}}\n")
                  .find("line 2: longer than 262144 bytes"),
              std::string::npos);
    EXPECT_NE(refusal_of(kHeader + event + "m\", \"args\": {\"a\": [[[[1]]]]}}}\n")
                  .find("line 2: nested deeper than a recovery file's lines are"),
              std::string::npos);
}

/// A database file alone in a new folder (recovery files go beside it): its path.
std::filesystem::path clinic_in_a_folder_of_its_own(const std::string& folder_name) {
    const auto folder = testing::temp_path(folder_name);
    std::filesystem::create_directories(folder);
    return folder / "clinic.sqlite";
}

TEST(RunRecoveries, TheFilesOfThisDatabaseAreFoundAndAnotherDatabasesAreNot) {
    const auto database = clinic_in_a_folder_of_its_own("recoveries-found");
    const auto folder = database.parent_path();
    auto fixture = testing::store_with_run(database);
    const auto file = testing::recovery_file_of_a_full_database(database, fixture.run.id, 300);
    ASSERT_EQ(file.parent_path(), folder) << "the first place is beside the database";

    const auto other = folder / "other.sqlite";
    auto other_fixture = testing::store_with_run(other);
    const auto others_file = testing::recovery_file_of_a_full_database(other, other_fixture.run.id, 300);

    const std::vector<PendingRecovery> pending = find_run_recoveries(database);
    ASSERT_EQ(pending.size(), 1u);
    EXPECT_EQ(pending[0].file, file);
    EXPECT_EQ(pending[0].header.run_id, fixture.run.id);
    EXPECT_TRUE(pending[0].problem.empty()) << pending[0].problem;
    EXPECT_GT(pending[0].size_bytes, 0u);
    ASSERT_EQ(find_run_recoveries(other).size(), 1u);
    EXPECT_EQ(find_run_recoveries(other)[0].file, others_file);

    // Imported, its rows are the run's; the file stays for whoever imported it to remove.
    const RecoveredRows recovered = import_run_recovery(fixture.store, file);
    EXPECT_EQ(recovered.samples, 300);
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 300);
    EXPECT_TRUE(std::filesystem::exists(file));
}

TEST(RunRecoveries, AFileItsRunStillWritesIsInUseAndNotImportedUntilTheRunIsClosed) {
    const auto database = clinic_in_a_folder_of_its_own("recoveries-in-use");
    auto fixture = testing::store_with_run(database);
    SampleWriterOptions options;
    options.flush_interval = std::chrono::milliseconds(10);
    options.max_kept_rows = 50;  // past this the rows go to the file while the run goes on
    options.max_page_count = testing::fill_to_the_last_page(database).page_count;
    SampleWriter writer(database, fixture.run.id, options);
    for (const LoggedSample& sample : testing::logged_samples(200)) {
        writer.push(sample);
    }
    EXPECT_FALSE(writer.flush());
    ASSERT_EQ(writer.recovery().files.size(), 1u);
    const auto file = writer.recovery().files[0];
    const std::vector<PendingRecovery> during = find_run_recoveries(database);
    ASSERT_EQ(during.size(), 1u);
    EXPECT_TRUE(during[0].in_use);
    try {
        import_run_recovery(fixture.store, file);
        ADD_FAILURE() << "imported while its run still writes to it";
    } catch (const StoreError& error) {
        EXPECT_NE(std::string(error.what()).find("still writing to it"), std::string::npos) << error.what();
    }
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 0);
    writer.close();
    EXPECT_FALSE(find_run_recoveries(database).at(0).in_use);
    EXPECT_EQ(import_run_recovery(fixture.store, file).samples, 200);
}

/// The file's contents, read as the import reads them.
RunRecoveryContents contents_of(const std::filesystem::path& file) {
    std::ifstream stream(file);
    return parse_run_recovery(stream, file.string());
}

TEST(RunRecoveries, AFileWhoseFirstRowsReachedTheDatabaseAddsOnlyTheRest) {
    // A process killed after a commit and before it cut the file's copy of those rows: the database holds
    // the first 120 samples (one without the answer that came after the commit), the file all 300.
    const auto database = clinic_in_a_folder_of_its_own("recoveries-half-there");
    auto fixture = testing::store_with_run(database);
    const auto file = testing::recovery_file_of_a_full_database(database, fixture.run.id, 300);
    RunRecoveryContents contents = contents_of(file);
    ASSERT_EQ(contents.samples.size(), 300u);
    std::vector<LoggedSample> committed(contents.samples.begin(), contents.samples.begin() + 120);
    ASSERT_TRUE(committed[3].measured_lengths_m);
    committed[3].measured_lengths_m.reset();  // its answer came after the commit: the file has it
    committed[3].device.reset();
    fixture.store.append(fixture.run.id, committed);

    const RecoveredRows recovered = import_run_recovery(fixture.store, file);
    EXPECT_EQ(recovered.samples, 180);
    EXPECT_EQ(recovered.samples_there, 120);
    EXPECT_EQ(recovered.measurements, 1) << "sample 3's measured lengths, which the run lacked";
    const std::vector<LoggedSample> read = fixture.store.samples(fixture.run.id);
    ASSERT_EQ(read.size(), 300u);
    for (std::size_t i = 0; i < read.size(); ++i) {
        EXPECT_EQ(read[i].sequence, static_cast<std::int64_t>(i));
        EXPECT_EQ(read[i].measured_lengths_m, contents.samples[i].measured_lengths_m) << i;
        EXPECT_EQ(read[i].device, contents.samples[i].device) << i;
    }
}

TEST(RunRecoveries, AFileThatDisagreesWithItsRunIsRefusedWholeNamingTheSample) {
    const auto database = clinic_in_a_folder_of_its_own("recoveries-disagree");
    auto fixture = testing::store_with_run(database);
    const auto file = testing::recovery_file_of_a_full_database(database, fixture.run.id, 200);
    std::vector<LoggedSample> other = contents_of(file).samples;
    other.resize(50);
    other[42].commanded.lengths_m.x() += 1e-6;  // another run's pose under this run's sequence
    fixture.store.append(fixture.run.id, other);
    try {
        import_run_recovery(fixture.store, file);
        ADD_FAILURE() << "a file that disagrees with its run was imported";
    } catch (const StoreError& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find("nothing was imported: sample 42 is in the run already with another commanded"),
                  std::string::npos)
            << what;
    }
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 50);
}

TEST(RunRecoveries, AFileWithASampleTwiceIsRefusedWholeNamingTheSample) {
    const auto database = clinic_in_a_folder_of_its_own("recoveries-twice");
    auto fixture = testing::store_with_run(database);
    const auto file = testing::recovery_file_of_a_full_database(database, fixture.run.id, 20);
    std::string text = testing::file_bytes(file);
    const std::size_t first = text.find("{\"sample\":");
    ASSERT_NE(first, std::string::npos);
    text += text.substr(first, text.find('\n', first) + 1 - first);  // its first sample again
    std::ofstream(file, std::ios::trunc) << text;
    try {
        import_run_recovery(fixture.store, file);
        ADD_FAILURE() << "a file with a sample twice was imported";
    } catch (const StoreError& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find("nothing was imported: sample 0 is in the file twice"), std::string::npos)
            << what;
    }
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 0);
}

TEST(RunRecoveries, ADamagedFileNamedAsThisDatabasesIsListedWithWhatIsWrong) {
    const auto database = clinic_in_a_folder_of_its_own("recoveries-damaged");
    const auto folder = database.parent_path();
    testing::store_with_run(database);
    std::ofstream(folder / "clinic.sqlite.run-3-20261217T230000Z.recovery.jsonl") << "\x01\x02 not json\n";
    std::ofstream(folder / "elsewhere.sqlite.run-3-20261217T230000Z.recovery.jsonl") << "not json either\n";
    std::filesystem::create_symlink(folder / "clinic.sqlite.run-3-20261217T230000Z.recovery.jsonl",
                                    folder / "clinic.sqlite.run-4-20261217T230000Z.recovery.jsonl");
    const std::vector<PendingRecovery> pending = find_run_recoveries(database);
    ASSERT_EQ(pending.size(), 1u) << "the other database's file and the link are not this database's";
    EXPECT_EQ(pending[0].file.filename(), "clinic.sqlite.run-3-20261217T230000Z.recovery.jsonl");
    EXPECT_NE(pending[0].problem.find("line 1: not valid JSON"), std::string::npos) << pending[0].problem;
}

TEST(RunRecoveries, AFileAnotherAccountCouldHaveWrittenIsNeverImportable) {
    const auto database = clinic_in_a_folder_of_its_own("recoveries-foreign");
    const auto folder = database.parent_path();
    auto fixture = testing::store_with_run(database);
    // A forged file, well formed and naming this database, but open to others' writes.
    const auto forged =
        folder / ("clinic.sqlite.run-" + std::to_string(fixture.run.id) + "-x.recovery.jsonl");
    std::ofstream(forged) << "{\"format\": \"talus-run-recovery\", \"version\": 1, \"run_id\": "
                          << fixture.run.id << ", \"database\": \""
                          << std::filesystem::weakly_canonical(database).string() << "\"}\n";
    std::filesystem::permissions(forged, std::filesystem::perms::others_write,
                                 std::filesystem::perm_options::add);
    // And one whose first line never ends.
    const auto endless = folder / "clinic.sqlite.run-9-y.recovery.jsonl";
    std::ofstream(endless) << std::string(100 * 1024, '{');
    std::vector<PendingRecovery> pending = find_run_recoveries(database);
    ASSERT_EQ(pending.size(), 2u);
    std::sort(pending.begin(), pending.end(),
              [](const PendingRecovery& a, const PendingRecovery& b) { return a.file < b.file; });
    EXPECT_NE(pending[0].problem.find("others may write to it"), std::string::npos) << pending[0].problem;
    EXPECT_NE(pending[1].problem.find("longer than 65536 bytes"), std::string::npos) << pending[1].problem;
    if (::geteuid() == 0) {  // only root can give a file to another account
        std::filesystem::permissions(forged, std::filesystem::perms::others_write,
                                     std::filesystem::perm_options::remove);
        ASSERT_EQ(::chown(forged.c_str(), 65534, 65534), 0);
        const auto again = find_run_recoveries(database);
        const auto found = std::find_if(again.begin(), again.end(),
                                        [&](const PendingRecovery& p) { return p.file == forged; });
        ASSERT_NE(found, again.end());
        EXPECT_NE(found->problem.find("belongs to another account"), std::string::npos) << found->problem;
    }
}

/// Recovery files imported on either backend: a file is believed only where it cannot change what the
/// database recorded, and only in the database it was written for.
class RunRecoveryImportOnBothBackends : public testing::StoreBackendTest {
  protected:
    /// A file for `store`'s run `run_id`, made now, with `samples` (and the rest of `contents`).
    std::filesystem::path file_for(const SessionStore& store, std::int64_t run_id,
                                   RunRecoveryContents contents, const std::string& name) const {
        contents.header = {run_id, detail::recovery_database_name(store.location()), utc_now_iso8601(),
                           store.database_id()};
        const auto file = testing::temp_path(name);
        std::ofstream(file, std::ios::trunc) << run_recovery_text(contents);
        return file;
    }

    static std::string refusal(SessionStore& store, const std::filesystem::path& file) {
        try {
            import_run_recovery(store, file);
        } catch (const StoreError& error) {
            return error.what();
        }
        return "(imported)";
    }
};

TEST_P(RunRecoveryImportOnBothBackends, AFileForAnotherDatabaseIsRefusedNamingBoth) {
    auto ours = testing::store_with_run(fresh_location("ours.sqlite"));
    auto theirs = testing::store_with_run(fresh_location("theirs.sqlite"));
    ASSERT_EQ(ours.run.id, theirs.run.id) << "the same run id in two databases";
    ASSERT_NE(ours.store.database_id(), theirs.store.database_id());
    RunRecoveryContents contents;
    contents.samples = testing::logged_samples(10);
    const auto file = file_for(theirs.store, theirs.run.id, contents, "theirs.recovery.jsonl");
    const std::string refused = refusal(ours.store, file);
    EXPECT_NE(
        refused.find("nothing was imported: it was written for the database " + theirs.store.database_id()),
        std::string::npos)
        << refused;
    EXPECT_NE(refused.find("is the database " + ours.store.database_id()), std::string::npos) << refused;
    EXPECT_EQ(ours.store.sample_count(ours.run.id), 0);
    EXPECT_EQ(import_run_recovery(theirs.store, file).samples, 10) << "its own database takes it";
}

TEST_P(RunRecoveryImportOnBothBackends, AClosedRunTakesOnlyWhatItLacksAndNothingItRecordedChanges) {
    auto fixture = testing::store_with_run(fresh_location("closed.sqlite"));
    std::vector<LoggedSample> samples = testing::logged_samples(20);
    ASSERT_TRUE(samples[3].measured_lengths_m);
    fixture.store.append(fixture.run.id, std::span(samples).first(10));
    RunRecoveryContents contents;
    contents.samples = samples;  // made during the run: the last 10 never reached the database
    const auto lacking = file_for(fixture.store, fixture.run.id, contents, "lacking.recovery.jsonl");
    // Another outcome than the one recorded, or another measurement of a sample that has one.
    RunRecoveryContents completed = contents;
    completed.outcome = RunOutcome::kCompleted;
    completed.ended_at = utc_now_iso8601();
    const auto other_outcome = file_for(fixture.store, fixture.run.id, completed, "outcome.recovery.jsonl");
    RunRecoveryContents remeasured = contents;
    remeasured.measurements.push_back(
        Measurement{3, Eigen::Vector3d(0.2, 0.2, 0.2), std::nullopt, std::nullopt});
    const auto overwriting = file_for(fixture.store, fixture.run.id, remeasured, "remeasured.recovery.jsonl");
    fixture.store.finish_run(fixture.run.id, RunOutcome::kStopped);

    EXPECT_NE(refusal(fixture.store, other_outcome)
                  .find("was closed (stopped) and the file may only add what it "
                        "lacks, and the file says it ended completed"),
              std::string::npos)
        << refusal(fixture.store, other_outcome);
    EXPECT_NE(refusal(fixture.store, overwriting).find("would write over the measured values of sample 3"),
              std::string::npos)
        << refusal(fixture.store, overwriting);
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 10);
    EXPECT_EQ(fixture.store.samples(fixture.run.id)[3].measured_lengths_m, samples[3].measured_lengths_m);
    EXPECT_EQ(fixture.store.run(fixture.run.id)->outcome, RunOutcome::kStopped);

    // The disk was full during the run and had room for its end: the rows it lacks are added.
    const RecoveredRows recovered = import_run_recovery(fixture.store, lacking);
    EXPECT_EQ(recovered.samples, 10);
    EXPECT_EQ(recovered.samples_there, 10);
    EXPECT_EQ(fixture.store.run(fixture.run.id)->outcome, RunOutcome::kStopped);
}

TEST_P(RunRecoveryImportOnBothBackends, AFileMadeAfterItsRunWasClosedIsNotItsRecord) {
    auto fixture = testing::store_with_run(fresh_location("after.sqlite"));
    fixture.store.finish_run(fixture.run.id, RunOutcome::kEmergencyStop, "2000-01-01T00:00:00Z");
    RunRecoveryContents invented;
    invented.samples = testing::logged_samples(20);
    invented.outcome = RunOutcome::kCompleted;
    invented.ended_at = utc_now_iso8601();
    const auto file = file_for(fixture.store, fixture.run.id, invented, "invented.recovery.jsonl");
    EXPECT_NE(
        refusal(fixture.store, file)
            .find("after its run " + std::to_string(fixture.run.id) + " was closed (2000-01-01T00:00:00Z)"),
        std::string::npos)
        << refusal(fixture.store, file);
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 0);
}

TEST_P(RunRecoveryImportOnBothBackends, AFileOfAnOlderTalusIsImportedOnlyIntoTheOpenRunOfTheDatabaseItNames) {
    auto fixture = testing::store_with_run(fresh_location("older.sqlite"));
    RunRecoveryContents contents;
    contents.samples = testing::logged_samples(5);
    contents.header = {fixture.run.id, "/elsewhere/clinic.sqlite", utc_now_iso8601(), ""};
    const auto elsewhere = testing::temp_path("older-elsewhere.recovery.jsonl");
    std::ofstream(elsewhere) << run_recovery_text(contents);
    EXPECT_NE(refusal(fixture.store, elsewhere)
                  .find("written by an older talus for '/elsewhere/clinic.sqlite' and names no database id"),
              std::string::npos)
        << refusal(fixture.store, elsewhere);
    contents.header.database = detail::recovery_database_name(fixture.store.location());
    const auto here = testing::temp_path("older-here.recovery.jsonl");
    std::ofstream(here) << run_recovery_text(contents);
    EXPECT_EQ(import_run_recovery(fixture.store, here).samples, 5);
    fixture.store.finish_run(fixture.run.id, RunOutcome::kStopped);
    EXPECT_NE(refusal(fixture.store, here)
                  .find("a file of an older talus (no database id) is imported only into "
                        "a run that is still open"),
              std::string::npos)
        << refusal(fixture.store, here);
}

TALUS_ON_BOTH_BACKENDS(RunRecoveryImportOnBothBackends);

}  // namespace
}  // namespace talus::sessions
