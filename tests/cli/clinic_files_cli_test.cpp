// The clinic's database file as talus-cli leaves it: owner-only whatever the umask, refused when its schema
// version is unknown or a page is damaged (with nothing changed), text that is not UTF-8 refused on the way
// in and repaired on the way out, and talus-cli db check.
#include <sqlite3.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "support/file_modes.hpp"
#include "support/store_fixtures.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/run_recorder.hpp"
#include "talus/sessions/session_store.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::testing {
namespace {

using nlohmann::json;

const std::string kResources = TALUS_RESOURCE_DIR;
const std::string kPlan = R"({"format": "talus-plan", "version": 1, "name": "cli", "exercises": [
    {"movement": "dorsiflexion", "from_deg": -10, "to_deg": 15, "speed_deg_s": 10, "repetitions": 2}]})";

std::string fresh_path(const std::string& name) {
    const std::string path = write_temp_file(name, "");
    std::filesystem::remove(path);
    return path;
}

void expect_exit(const CliResult& result, int status, const std::vector<std::string>& in_stderr) {
    EXPECT_EQ(result.exit_status, status) << result.err << result.out;
    for (const std::string& part : in_stderr) {
        EXPECT_NE(result.err.find(part), std::string::npos)
            << "stderr should say '" << part << "', got: " << result.err;
    }
}

TEST(ClinicFilesCli, TheDatabaseAndItsDirectoriesAreOwnerOnlyWhateverTheUmask) {
    const std::filesystem::path home = fresh_path("umask-home");
    const std::filesystem::path data = home / "share";
    {
        const UmaskGuard open_to_all(0);
        ::setenv("XDG_DATA_HOME", data.c_str(), 1);
        const CliResult added = run_cli({"patients", "add", "--code", "U-1"});
        ::unsetenv("XDG_DATA_HOME");
        ASSERT_EQ(added.exit_status, 0) << added.err;
    }
    const std::filesystem::path file = data / "talus" / "talus.sqlite";
    ASSERT_TRUE(std::filesystem::exists(file));
    EXPECT_EQ(mode_of(file), 0600u);
    EXPECT_EQ(mode_of(data / "talus"), 0700u);
    EXPECT_EQ(mode_of(data), 0700u);
    EXPECT_EQ(mode_of(home), 0700u);
}

TEST(ClinicFilesCli, APathWithNoDatabaseIsRefusedUntilAPatientAddStartsOne) {
    const std::string db = fresh_path("mistyped.sqlite");
    const std::string plan = write_temp_file("missing-db-plan.json", kPlan);
    const std::string refused = "there is no clinic database at " + db;
    for (const std::vector<std::string>& words : std::vector<std::vector<std::string>>{
             {"patients", "list", "--db", db},
             {"patients", "assess", "--code", "M-1", "--rom", "-5,5,-10,12,-3,10", "--db", db},
             {"patients", "progress", "--code", "M-1", "--db", db},
             {"runs", "list", "--db", db},
             {"replay", "--run", "1", "--db", db},
             {"db", "recover", plan, "--db", db},
             {"run", plan, "--patient", "M-1", "--db", db, "--strapped", "--limits-confirmed",
              "--pain-before", "0"}}) {
        expect_exit(run_cli(words), 2, {refused, "patients add"});
        EXPECT_FALSE(std::filesystem::exists(db)) << words.front() << " made " << db;
    }
    const CliResult added = run_cli({"patients", "add", "--code", "M-1", "--db", db});
    ASSERT_EQ(added.exit_status, 0) << added.err;
    EXPECT_NE(added.err.find("new, empty clinic database at " + db), std::string::npos) << added.err;
    const CliResult listed = run_cli({"patients", "list", "--db", db});
    ASSERT_EQ(listed.exit_status, 0) << listed.err;
    EXPECT_EQ(json::parse(listed.out).size(), 1u);
    EXPECT_EQ(listed.err.find("new, empty"), std::string::npos) << listed.err;
}

TEST(ClinicFilesCli, AnExistingFileOpenToOthersIsMadePrivateWithANote) {
    const std::string db = fresh_path("open.sqlite");
    ASSERT_EQ(run_cli({"patients", "add", "--code", "O-1", "--db", db}).exit_status, 0);
    ASSERT_EQ(::chmod(db.c_str(), 0644), 0);
    const CliResult listed = run_cli({"patients", "list", "--db", db});
    expect_exit(listed, 0, {"note", db, "0644", "0600"});
    EXPECT_EQ(json::parse(listed.out).size(), 1u);
    EXPECT_EQ(mode_of(db), 0600u);
}

TEST(ClinicFilesCli, ASchemaVersionTheProgramDoesNotKnowIsRefusedAndNothingIsWritten) {
    // The next version is one this program does not know yet, whatever the latest is.
    for (const int version : {-1, -2147483647 - 1, sessions::kSchemaVersion + 1, 99}) {
        const std::string db = fresh_path("version" + std::to_string(version) + ".sqlite");
        ASSERT_EQ(run_cli({"patients", "add", "--code", "V-1", "--db", db}).exit_status, 0);
        execute_sql(db, "PRAGMA user_version = " + std::to_string(version));
        const std::string before = file_bytes(db);
        const CliResult listed = run_cli({"patients", "list", "--db", db});
        expect_exit(listed, 2, {db, "schema version " + std::to_string(version), "nothing was changed"});
        EXPECT_TRUE(listed.out.empty()) << listed.out;
        EXPECT_EQ(file_bytes(db), before) << "version " << version;
        const CliResult added = run_cli({"patients", "add", "--code", "V-2", "--db", db});
        expect_exit(added, 2, {"schema version " + std::to_string(version)});
        EXPECT_EQ(file_bytes(db), before) << "version " << version;
    }
}

TEST(ClinicFilesCli, TextThatIsNotUtf8IsRefusedAndNothingIsWritten) {
    const std::string db = fresh_path("utf8.sqlite");
    expect_exit(run_cli({"patients", "add", "--code", "T-1", "--name", "Ana \xff", "--db", db}), 2,
                {"patient name", "not valid UTF-8"});
    expect_exit(run_cli({"patients", "add", "--code", "T-\xc3", "--db", db}), 2,
                {"patient code", "not valid UTF-8"});
    expect_exit(run_cli({"patients", "add", "--code", "T-1", "--sport", "f\xe9tbol", "--db", db}), 2,
                {"patient sport", "not valid UTF-8"});
    expect_exit(run_cli({"patients", "add", "--code", "T-1", "--notes", "grade \xc0\xaf", "--db", db}), 2,
                {"patient notes", "not valid UTF-8"});
    expect_exit(run_cli({"patients", "add", "--code", "T\x01", "--db", db}), 2,
                {"patient code", "control character (U+0001)"});
    expect_exit(run_cli({"patients", "add", "--code", std::string(33, 'X'), "--db", db}), 2,
                {"patient code", "33 characters"});
    const CliResult listed = run_cli({"patients", "list", "--db", db});
    ASSERT_EQ(listed.exit_status, 0) << listed.err;
    EXPECT_TRUE(json::parse(listed.out).empty()) << listed.out;
}

TEST(ClinicFilesCli, CodesAreTrimmedAndUniqueRegardlessOfCase) {
    const std::string db = fresh_path("case.sqlite");
    const CliResult added = run_cli({"patients", "add", "--code", "  Ñu-1 ", "--db", db});
    ASSERT_EQ(added.exit_status, 0) << added.err;
    EXPECT_EQ(json::parse(added.out)["code"], "Ñu-1");
    expect_exit(run_cli({"patients", "add", "--code", "ñU-1", "--db", db}), 2,
                {"already exists as 'Ñu-1'", "regardless of case"});
    // Found in any case, as the one patient it is.
    const CliResult assessed =
        run_cli({"patients", "assess", "--code", "ÑU-1", "--rom", "-5,5,-10,12,-3,10", "--db", db});
    ASSERT_EQ(assessed.exit_status, 0) << assessed.err;
    EXPECT_EQ(json::parse(run_cli({"patients", "list", "--db", db}).out).size(), 1u);
}

TEST(ClinicFilesCli, RowsAnOlderTalusWroteWithOtherBytesDoNotBreakTheListForEveryone) {
    const std::string db = fresh_path("old-bytes.sqlite");
    ASSERT_EQ(run_cli({"patients", "add", "--code", "OK-1", "--name", "Ana", "--db", db}).exit_status, 0);
    ASSERT_EQ(run_cli({"patients", "add", "--code", "OLD-2", "--db", db}).exit_status, 0);
    execute_sql(db,
                "UPDATE patients SET name = CAST(X'4265ff6e' AS TEXT), code = CAST(X'4f4c442dfe32' AS TEXT) "
                "WHERE code = 'OLD-2'");
    const CliResult listed = run_cli({"patients", "list", "--db", db});
    expect_exit(listed, 0, {"not valid UTF-8", "replacement characters"});
    const json patients = json::parse(listed.out);
    ASSERT_EQ(patients.size(), 2u);
    EXPECT_EQ(patients[0]["code"], "OK-1");
    EXPECT_FALSE(patients[0].contains("text_repaired"));
    EXPECT_EQ(patients[1]["code"],
              "OLD-\xef\xbf\xbd"
              "2");
    EXPECT_EQ(patients[1]["name"], "Be\xef\xbf\xbdn");
    EXPECT_EQ(patients[1]["text_repaired"], json::array({"code", "name"}));
    // The repaired patient can be given a proper code.
    const CliResult renamed = run_cli({"patients", "rename", "--code",
                                       "OLD-\xef\xbf\xbd"
                                       "2",
                                       "--to", "OLD-2", "--db", db});
    ASSERT_EQ(renamed.exit_status, 0) << renamed.err;
    EXPECT_EQ(json::parse(renamed.out)["code"], "OLD-2");
}

TEST(ClinicFilesCli, ADamagedFileIsNamedAsDamagedAndDbCheckSaysWhat) {
    const std::string db = fresh_path("damaged.sqlite");
    database_with_finished_run(std::filesystem::path(db), "D-1", 20000);
    const CliResult intact = run_cli({"db", "check", "--db", db});
    ASSERT_EQ(intact.exit_status, 0) << intact.err << intact.out;
    const json fine = json::parse(intact.out);
    EXPECT_TRUE(fine["intact"].get<bool>());
    EXPECT_EQ(fine["integrity"], json::array({"ok"}));
    EXPECT_EQ(fine["schema_version"], sessions::kSchemaVersion);

    corrupt_a_page_of(db, "samples");
    const std::string before = file_bytes(db);
    const CliResult listed = run_cli({"patients", "list", "--db", db});
    expect_exit(listed, 2, {db + " is damaged", "nothing was changed", "talus-cli db check --db " + db});
    EXPECT_TRUE(listed.out.empty()) << listed.out;
    expect_exit(run_cli({"patients", "add", "--code", "D-2", "--db", db}), 2, {"is damaged"});
    EXPECT_EQ(file_bytes(db), before);

    const CliResult checked = run_cli({"db", "check", "--db", db});
    expect_exit(checked, 1, {db + " is damaged", "Page "});
    const json report = json::parse(checked.out);
    EXPECT_FALSE(report["intact"].get<bool>());
    ASSERT_FALSE(report["integrity"].empty());
    EXPECT_NE(report["integrity"][0].get<std::string>().find("Page "), std::string::npos) << report.dump(2);
    EXPECT_EQ(file_bytes(db), before);
}

TEST(ClinicFilesCli, DbCheckBadInputAndFilesThatAreNotDatabases) {
    expect_exit(run_cli({"db", "check", "--db", "/nonexistent/talus.sqlite"}), 2,
                {"/nonexistent/talus.sqlite"});
    expect_exit(run_cli({"db"}), 2, {"which action"});
    expect_exit(run_cli({"db", "repair"}), 2, {"unknown action 'repair'"});
    expect_exit(run_cli({"db", "check", "--db", fresh_path("x.sqlite"), "--fast", "1"}), 2,
                {"unknown option --fast"});
    const std::string junk = write_temp_file("junk-check.sqlite", std::string(8192, 'j'));
    const CliResult checked = run_cli({"db", "check", "--db", junk});
    expect_exit(checked, 1, {"not an SQLite database"});
    EXPECT_FALSE(json::parse(checked.out)["intact"].get<bool>());
    EXPECT_EQ(file_bytes(junk), std::string(8192, 'j'));
}

TEST(ClinicFilesCli, DbRecoverImportsWhatAFullDatabaseCouldNotTakeOnce) {
    const std::string db = fresh_path("recover.sqlite");
    database_with_finished_run(std::filesystem::path(db), "D-1", 10);
    sessions::RecordedRun recorded;
    {
        sessions::SessionStore store(db);
        const sessions::RunRecord first = store.runs().front();
        sessions::SampleWriterOptions full;
        const FilledDatabase filled = fill_to_the_last_page(db);
        full.max_page_count = filled.page_count;  // held at the size the run's row brings it to
        sessions::RunRecorder recorder(
            store, {first.patient_id, std::nullopt, first.plan_json, first.profile_json, "sim"}, full);
        const kinematics::DeviceProfile profile =
            kinematics::load_device_profile(kResources + "/devices/default.json");
        const sessions::Trajectory trajectory = sessions::expand_plan(
            sessions::parse_plan(kPlan), kinematics::make_mechanism(profile), kinematics::FootSide::kRight);
        for (int i = 0; i < 300; ++i) {
            sessions::LoggedSample sample;
            sample.sequence = i;
            sample.commanded = trajectory.samples[static_cast<std::size_t>(i)];
            recorder.writer().push(sample);
        }
        recorded = recorder.finish(sessions::RunOutcome::kStopped);
        remove_filler(db, filled);
    }
    ASSERT_EQ(recorded.recovery_files.size(), 1u) << recorded.log_problem.value_or("");
    const std::string file = recorded.recovery_files[0].string();
    const CliResult imported = run_cli({"db", "recover", file, "--db", db});
    ASSERT_EQ(imported.exit_status, 0) << imported.err;
    const json out = json::parse(imported.out);
    EXPECT_EQ(out["run_id"], recorded.run_id);
    EXPECT_EQ(out["samples"], 300);
    const CliResult listed = run_cli({"runs", "list", "--db", db});
    ASSERT_EQ(listed.exit_status, 0) << listed.err;
    EXPECT_EQ(json::parse(listed.out)[0]["samples"], 300);
    // Again: nothing is added, and the answer says that all of it was there.
    const CliResult again = run_cli({"db", "recover", file, "--db", db});
    ASSERT_EQ(again.exit_status, 0) << again.err;
    EXPECT_EQ(json::parse(again.out)["samples"], 0);
    EXPECT_EQ(json::parse(again.out)["already_there"]["samples"], 300);
    EXPECT_EQ(json::parse(run_cli({"runs", "list", "--db", db}).out)[0]["samples"], 300);
    expect_exit(run_cli({"db", "recover", "--db", db}), 2, {"which recovery file"});
    expect_exit(run_cli({"db", "recover", write_temp_file("not-recovery.jsonl", "{}\n"), "--db", db}), 2,
                {"not a talus run recovery file"});
    std::filesystem::remove(file);
}

TEST(ClinicFilesCli, DbWaitingListsTheFilesThatWaitAndRecoverAllImportsAndRemovesThem) {
    const std::filesystem::path folder = fresh_path("waiting");
    std::filesystem::create_directories(folder);
    const std::string db = (folder / "clinic.sqlite").string();
    const std::int64_t run_id = database_with_finished_run(db, "W-1", 10);
    // A second run of the same patient, whose rows a full disk sent to a file.
    std::int64_t second_run = 0;
    {
        sessions::SessionStore store(db);
        const sessions::RunRecord first = store.run(run_id).value();
        second_run =
            store.begin_run({first.patient_id, std::nullopt, first.plan_json, first.profile_json, "sim"}).id;
    }
    const std::filesystem::path file = recovery_file_of_a_full_database(db, second_run, 120);
    std::ofstream(folder / "clinic.sqlite.run-99-20261217T230000Z.recovery.jsonl") << "garbled\n";

    const CliResult listed = run_cli({"db", "waiting", "--db", db});
    ASSERT_EQ(listed.exit_status, 0) << listed.err;
    const json waiting = json::parse(listed.out);
    ASSERT_EQ(waiting.size(), 2u) << listed.out;
    const json& good = waiting[0]["file"] == file.string() ? waiting[0] : waiting[1];
    const json& bad = waiting[0]["file"] == file.string() ? waiting[1] : waiting[0];
    EXPECT_EQ(good["run_id"], second_run);
    EXPECT_EQ(good["patient"], "W-1");
    EXPECT_TRUE(good["importable"].get<bool>());
    EXPECT_FALSE(bad["importable"].get<bool>());
    EXPECT_NE(bad["why_not"].get<std::string>().find("not valid JSON"), std::string::npos) << bad;

    // The good one is imported and removed; the garbled one is named, left, and makes the answer no.
    const CliResult recovered = run_cli({"db", "recover", "--all", "--db", db});
    expect_exit(recovered, 1, {"1 imported, 1 not imported", "not valid JSON"});
    const json out = json::parse(recovered.out);
    ASSERT_EQ(out["imported"].size(), 1u);
    EXPECT_EQ(out["imported"][0]["samples"], 120);
    EXPECT_FALSE(std::filesystem::exists(file));
    EXPECT_EQ(sessions::SessionStore(db).sample_count(second_run), 120);
    expect_exit(run_cli({"db", "recover", "--all", file.string(), "--db", db}), 2, {"no file is named"});
    std::filesystem::remove(folder / "clinic.sqlite.run-99-20261217T230000Z.recovery.jsonl");
    const CliResult none = run_cli({"db", "recover", "--all", "--db", db});
    ASSERT_EQ(none.exit_status, 0) << none.err;
    EXPECT_NE(none.err.find("0 imported, 0 not imported"), std::string::npos) << none.err;
}

}  // namespace
}  // namespace talus::testing
