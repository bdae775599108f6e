// talus-cli validate, expand, patients, runs, replay: answers, "no" answers and every bad-input path.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "support/store_fixtures.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/session_store.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::testing {
namespace {

using nlohmann::json;

const std::string kResources = TALUS_RESOURCE_DIR;
const std::string kTemplate = kResources + "/protocols/lateral-sprain-2-mobility.json";
const std::string kPlan = R"({"format": "talus-plan", "version": 1, "name": "cli", "exercises": [
    {"movement": "dorsiflexion", "from_deg": -10, "to_deg": 15, "speed_deg_s": 10, "repetitions": 2}]})";

TEST(SessionsCli, ValidateAnswersYesForAShippedTemplate) {
    const CliResult result = run_cli({"validate", kTemplate});
    ASSERT_EQ(result.exit_status, 0) << result.err << result.out;
    const json out = json::parse(result.out);
    EXPECT_TRUE(out["valid"].get<bool>());
    EXPECT_GT(out["samples_checked"].get<int>(), 1000);
}

TEST(SessionsCli, ValidateAnswersNoWithTheViolationsForANarrowPatient) {
    const std::string plan = write_temp_file("plan.json", kPlan);
    const CliResult result = run_cli({"validate", plan, "--patient-rom", "-5,5,-5,8,-5,5"});
    ASSERT_EQ(result.exit_status, 1) << result.err;
    const json out = json::parse(result.out);
    EXPECT_FALSE(out["valid"].get<bool>());
    ASSERT_FALSE(out["violations"].empty());
    const json& first = out["violations"][0];
    EXPECT_EQ(first["limit"], "patient_range");
    EXPECT_EQ(first["axis"], "dorsiflexion");
    EXPECT_TRUE(first.contains("suggestion"));
    EXPECT_TRUE(result.err.empty()) << result.err;
}

TEST(SessionsCli, ValidateBadInput) {
    const std::string plan = write_temp_file("plan.json", kPlan);
    expect_bad_input({"validate"}, "which plan");
    expect_bad_input({"validate", plan, plan}, "one plan file at a time");
    expect_bad_input({"validate", "/nonexistent/plan.json"}, "/nonexistent/plan.json");
    expect_bad_input({"validate", write_temp_file("junk.json", "{\"format\": ")}, "not valid JSON");
    const std::string bad_speed =
        write_temp_file("bad.json", R"({"format": "talus-plan", "version": 1, "name": "b", "exercises": [
        {"movement": "eversion", "from_deg": 0, "to_deg": 5, "speed_deg_s": -1}]})");
    expect_bad_input({"validate", bad_speed}, "bad.json: exercises[0].speed_deg_s");
    expect_bad_input({"validate", plan, "--patient-rom", "1,2,3"}, "--patient-rom: expected 6");
    expect_bad_input({"validate", plan, "--patient-rom", "5,-5,0,1,0,1"}, "low end above its high end");
    expect_bad_input({"validate", plan, "--patient-rom", "a,1,0,1,0,1"}, "not a number");
    expect_bad_input({"validate", plan, "--condition-bound", "0.5"}, "--condition-bound");
    expect_bad_input({"validate", plan, "--profile", "/nonexistent/device.json"}, "/nonexistent/device.json");
    expect_bad_input({"validate", plan, "--patient-range", "1"}, "unknown option --patient-range");
    expect_bad_input({"validate", plan, "--patient-rom"}, "needs a value");
}

TEST(SessionsCli, ValidateRefusesWhatTheLimiterWouldRefuse) {
    // A keyframe one tick after the one before: zero analytic speed at both samples, 20 degrees in 10 ms.
    const std::string jump =
        write_temp_file("jump.json", R"({"format": "talus-plan", "version": 1, "name": "j",
        "exercises": [{"movement": "keyframes", "keyframes": [{"time_s": 0}, {"theta_deg": 20, "time_s": 0.01}]}]})");
    const CliResult result = run_cli({"validate", jump});
    ASSERT_EQ(result.exit_status, 1) << result.err << result.out;
    const json out = json::parse(result.out);
    ASSERT_FALSE(out["violations"].empty());
    EXPECT_EQ(out["violations"][0]["limit"], "actuator_speed");
}

TEST(SessionsCli, ValidateNamesTheFileOfADeepOrDuplicatedPlan) {
    const std::string deep =
        write_temp_file("deep.json", std::string(100000, '[') + std::string(100000, ']'));
    expect_bad_input({"validate", deep}, deep + ": nested deeper than 64 levels");
    const std::string twice =
        write_temp_file("twice.json", R"({"format": "talus-plan", "version": 1, "name": "t",
        "exercises": [{"movement": "eversion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5, "hold_s": 1,
                       "hold_s": 2}]})");
    expect_bad_input({"validate", twice}, twice + ": exercises[0].hold_s: appears twice");
    const std::string no_speed = write_temp_file("no-speed.json", R"({"name": "x", "base_radius_m": 0.08,
        "platform_radius_m": 0.1, "stroke_min_m": 0.2, "stroke_max_m": 0.35, "pivot_height_m": 0.265})");
    expect_bad_input({"validate", write_temp_file("plan.json", kPlan), "--profile", no_speed},
                     "missing required field 'max_actuator_speed_m_s'");
}

TEST(SessionsCli, ExpandWritesCsvFromNeutralToNeutral) {
    const std::string plan = write_temp_file("plan.json", kPlan);
    const CliResult result = run_cli({"expand", plan, "--rate", "50"});
    ASSERT_EQ(result.exit_status, 0) << result.err;
    std::istringstream csv(result.out);
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "t,psi,theta,phi,device_psi,device_theta,device_phi,l1,l2,l3");
    std::getline(csv, line);
    EXPECT_EQ(line.rfind("0,0,0,0,", 0), 0u) << line;
    std::string second;
    std::getline(csv, second);
    EXPECT_EQ(second.rfind("0.02,", 0), 0u) << second;  // 50 Hz
    std::string last = second;
    while (std::getline(csv, line)) {
        last = line;
    }
    EXPECT_NE(last.find(",0,0,0,"), std::string::npos) << last;
}

/// The CSV's rows as numbers, header dropped.
std::vector<std::vector<double>> csv_rows(const std::string& text) {
    std::istringstream csv(text);
    std::string line;
    std::getline(csv, line);
    std::vector<std::vector<double>> rows;
    while (std::getline(csv, line)) {
        std::vector<double> row;
        std::istringstream cells(line);
        std::string cell;
        while (std::getline(cells, cell, ',')) {
            row.push_back(std::stod(cell));
        }
        rows.push_back(row);
    }
    return rows;
}

TEST(SessionsCli, ExpandMirrorsThePlanForTheFootAndSaysWhichFoot) {
    const std::string plan = write_temp_file("eversion.json", R"({"format": "talus-plan", "version": 1,
        "name": "ev", "exercises": [{"movement": "eversion", "from_deg": -5, "to_deg": 12, "speed_deg_s": 10,
        "repetitions": 1}, {"movement": "abduction", "from_deg": -4, "to_deg": 6, "speed_deg_s": 10,
        "repetitions": 1}]})");
    const CliResult left = run_cli({"expand", plan, "--side", "left"});
    const CliResult right = run_cli({"expand", plan, "--side", "right"});
    ASSERT_EQ(left.exit_status, 0) << left.err;
    ASSERT_EQ(right.exit_status, 0) << right.err;
    EXPECT_NE(left.err.find("expanded for the left foot (--side)"), std::string::npos) << left.err;
    const auto left_rows = csv_rows(left.out);
    const auto right_rows = csv_rows(right.out);
    ASSERT_EQ(left_rows.size(), right_rows.size());
    double largest_left_device_phi = 0.0;
    double largest_length_difference_m = 0.0;
    for (std::size_t i = 0; i < left_rows.size(); ++i) {
        const auto& l = left_rows[i];
        const auto& r = right_rows[i];
        ASSERT_EQ(l.size(), 10u);
        for (int axis = 1; axis <= 3; ++axis) {
            EXPECT_DOUBLE_EQ(l[axis], r[axis]) << "the plan's angles are the same for both feet, row " << i;
        }
        // Right foot: device psi = -abduction, phi = eversion; left foot: psi = abduction, phi = -eversion.
        EXPECT_DOUBLE_EQ(r[4], -r[1]);
        EXPECT_DOUBLE_EQ(r[6], r[3]);
        EXPECT_DOUBLE_EQ(l[4], l[1]);
        EXPECT_DOUBLE_EQ(l[6], -l[3]);
        EXPECT_DOUBLE_EQ(l[5], l[2]);
        largest_left_device_phi = std::max(largest_left_device_phi, -l[6]);
        for (int leg = 7; leg < 10; ++leg) {
            largest_length_difference_m = std::max(largest_length_difference_m, std::abs(l[leg] - r[leg]));
        }
    }
    EXPECT_NEAR(largest_left_device_phi, 12.0, 1e-6);
    EXPECT_GT(largest_length_difference_m, 1e-3);
}

TEST(SessionsCli, ExpandAndValidateTakeThePlansPatientsSideFromTheDatabase) {
    const std::string db = fresh_db("sides.sqlite");
    ASSERT_EQ(run_cli({"patients", "add", "--code", "L-1", "--side", "left", "--db", db}).exit_status, 0);
    const std::string plan = write_temp_file("for-l1.json", R"({"format": "talus-plan", "version": 1,
        "name": "ev", "patient": "L-1", "exercises": [{"movement": "eversion", "from_deg": -5, "to_deg": 12,
        "speed_deg_s": 10, "repetitions": 1}]})");
    const CliResult expanded = run_cli({"expand", plan, "--db", db});
    ASSERT_EQ(expanded.exit_status, 0) << expanded.err;
    EXPECT_NE(expanded.err.find("left foot (the patient's injured side)"), std::string::npos) << expanded.err;
    const CliResult validated = run_cli({"validate", plan, "--db", db});
    ASSERT_EQ(validated.exit_status, 0) << validated.err;
    EXPECT_EQ(json::parse(validated.out)["side"], "left");
    EXPECT_EQ(json::parse(run_cli({"validate", plan, "--db", db, "--side", "right"}).out)["side"], "right");
    // Without a database the platform's default foot, said as such.
    const CliResult no_db = run_cli({"expand", write_temp_file("plain.json", kPlan)});
    EXPECT_NE(no_db.err.find("right foot (no --side and no recorded side"), std::string::npos) << no_db.err;
}

TEST(SessionsCli, ExpandBadInput) {
    expect_bad_input({"expand", write_temp_file("s.json", kPlan), "--side", "middle"},
                     "--side must be left or right, got 'middle'");
    expect_bad_input({"validate", write_temp_file("s.json", kPlan), "--side", ""}, "--side");
    expect_bad_input(
        {"expand", write_temp_file("s.json", R"({"format": "talus-plan", "version": 1, "name": "x",
        "patient": "Q", "exercises": [{"movement": "eversion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5}]})"),
         "--db", "/nonexistent/talus.sqlite"},
        "there is no database at /nonexistent/talus.sqlite");
    const std::string plan = write_temp_file("plan.json", kPlan);
    expect_bad_input({"expand"}, "which plan");
    expect_bad_input({"expand", plan, "--rate", "0"}, "--rate must be 50..500 Hz");
    expect_bad_input({"expand", plan, "--rate", "1000"}, "--rate must be 50..500 Hz");
    expect_bad_input({"expand", plan, "--rate", "fast"}, "--rate: 'fast' is not a number");
    expect_bad_input({"expand", plan, "--rates", "5"}, "unknown option --rates");
    expect_bad_input({"expand", write_temp_file("e.json", R"({"format": "talus-plan", "version": 1})")},
                     "name");
}

TEST(SessionsCli, PatientsAddListAssessAndProgress) {
    const std::string db = fresh_db("patients.sqlite");
    const CliResult added = run_cli({"patients", "add", "--code", "P-001", "--name", "Ana", "--birth-year",
                                     "2001", "--sport", "basketball", "--side", "right", "--db", db});
    ASSERT_EQ(added.exit_status, 0) << added.err;
    const json patient = json::parse(added.out);
    EXPECT_EQ(patient["code"], "P-001");
    EXPECT_EQ(patient["birth_year"], 2001);
    EXPECT_EQ(patient["injured_side"], "right");
    const CliResult listed = run_cli({"patients", "list", "--db", db});
    ASSERT_EQ(listed.exit_status, 0) << listed.err;
    EXPECT_EQ(json::parse(listed.out).size(), 1u);
    const CliResult assessed =
        run_cli({"patients", "assess", "--code", "P-001", "--rom", "-5,5,-10,12,-3,10", "--db", db});
    ASSERT_EQ(assessed.exit_status, 0) << assessed.err;
    EXPECT_EQ(json::parse(assessed.out)["dorsiflexion_deg"][1], 12.0);
    EXPECT_EQ(json::parse(assessed.out)["source"], "manual");
    {
        // One measured on the device, as the console's jog records it.
        sessions::SessionStore store(db);
        const std::int64_t patient_id = store.patient_by_code("P-001")->id;
        sessions::AssessmentOrigin origin;
        origin.source = sessions::AssessmentSource::kDevice;
        origin.jog_speed_deg_s = 5.0;
        store.add_assessment(patient_id, store.latest_assessment(patient_id)->pain_free, {}, std::nullopt,
                             origin);
    }
    const CliResult progress = run_cli({"patients", "progress", "--code", "P-001", "--db", db});
    ASSERT_EQ(progress.exit_status, 0) << progress.err;
    const json assessments = json::parse(progress.out)["assessments"];
    ASSERT_EQ(assessments.size(), 2u);
    EXPECT_EQ(assessments[0]["source"], "manual");
    EXPECT_TRUE(assessments[0]["jog_speed_deg_s"].is_null());
    EXPECT_EQ(assessments[1]["source"], "device");
    EXPECT_EQ(assessments[1]["jog_speed_deg_s"], 5.0);
}

TEST(SessionsCli, PatientsBadInput) {
    const std::string db = fresh_db("patients-bad.sqlite");
    ASSERT_EQ(run_cli({"patients", "add", "--code", "P-1", "--db", db}).exit_status, 0);
    expect_bad_input({"patients", "--db", db}, "which action");
    expect_bad_input({"patients", "remove", "--db", db}, "unknown action 'remove'");
    expect_bad_input({"patients", "add", "--db", db}, "--code is required");
    expect_bad_input({"patients", "add", "--code", "P-1", "--db", db}, "'P-1' already exists");
    expect_bad_input({"patients", "add", "--code", "P-2", "--birth-year", "1850", "--db", db},
                     "--birth-year");
    expect_bad_input({"patients", "add", "--code", "P-2", "--birth-year", "old", "--db", db}, "--birth-year");
    expect_bad_input({"patients", "add", "--code", "P-2", "--side", "both", "--db", db},
                     "--side must be left or right");
    expect_bad_input({"patients", "add", "--code", "P-2", "--gender", "x", "--db", db},
                     "unknown option --gender");
    expect_bad_input({"patients", "list", "extra", "--db", db}, "unexpected argument 'extra'");
    expect_bad_input({"patients", "assess", "--code", "P-1", "--db", db}, "--rom");
    expect_bad_input({"patients", "assess", "--code", "P-1", "--rom", "5,-5,0,1,0,1", "--db", db}, "low end");
    expect_bad_input({"patients", "assess", "--code", "NOBODY", "--rom", "-5,5,0,1,0,1", "--db", db},
                     "no patient with code 'NOBODY'");
    expect_bad_input({"patients", "progress", "--db", db}, "--code is required");
    // Still exactly one patient: no failed command wrote anything.
    EXPECT_EQ(json::parse(run_cli({"patients", "list", "--db", db}).out).size(), 1u);
}

TEST(SessionsCli, DatabaseThatCannotBeUsedIsNamed) {
    const std::string junk = write_temp_file("junk.sqlite", std::string(8192, 'j'));
    expect_bad_input({"patients", "list", "--db", junk}, junk);
    expect_bad_input({"runs", "list", "--db", "/proc/talus-no/such.sqlite"}, "/proc/talus-no/such.sqlite");
    expect_bad_input({"patients", "list", "--db", ""}, "--db");
}

TEST(SessionsCli, DefaultDatabaseIsInTheUsersDataDirectory) {
    const std::filesystem::path home =
        std::filesystem::path(write_temp_file("xdg-marker", "")).parent_path() / "xdg";
    std::filesystem::create_directories(home);
    ::setenv("XDG_DATA_HOME", home.c_str(), 1);
    const CliResult added = run_cli({"patients", "add", "--code", "DEFAULT-DB"});
    ::unsetenv("XDG_DATA_HOME");
    ASSERT_EQ(added.exit_status, 0) << added.err;
    EXPECT_TRUE(std::filesystem::exists(home / "talus" / "talus.sqlite"));
}

TEST(SessionsCli, RunsListAndReplayToCsv) {
    const std::string db = fresh_db("runs.sqlite");
    const std::int64_t run_id = database_with_finished_run(std::filesystem::path(db), "P-9", 200);
    const CliResult listed = run_cli({"runs", "list", "--patient", "P-9", "--db", db});
    ASSERT_EQ(listed.exit_status, 0) << listed.err;
    const json runs = json::parse(listed.out);
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0]["outcome"], "completed");
    EXPECT_EQ(runs[0]["samples"], 200);
    const std::string csv = fresh_db("run.csv");
    const CliResult replayed = run_cli({"replay", "--run", std::to_string(run_id), "--csv", csv, "--db", db});
    ASSERT_EQ(replayed.exit_status, 0) << replayed.err;
    const json summary = json::parse(replayed.out);
    EXPECT_EQ(summary["tracking"]["measured_samples"], 100);
    EXPECT_NEAR(summary["tracking"]["max_length_error_m"].get<double>(), 0.0, 1e-12);
    EXPECT_EQ(summary["events"].size(), 1u);
    std::ifstream file(csv);
    int lines = 0;
    for (std::string line; std::getline(file, line);) {
        ++lines;
    }
    EXPECT_EQ(lines, 201);
}

TEST(SessionsCli, RunsAndReplayBadInput) {
    const std::string db = fresh_db("runs-bad.sqlite");
    const std::int64_t run_id = database_with_finished_run(std::filesystem::path(db), "P-9", 200);
    expect_bad_input({"runs", "--db", db}, "which action");
    expect_bad_input({"runs", "show", "--db", db}, "unknown action 'show'");
    expect_bad_input({"runs", "list", "--patient", "NOBODY", "--db", db}, "no patient with code 'NOBODY'");
    expect_bad_input({"replay", "--db", db}, "--run ID is required");
    expect_bad_input({"replay", "--run", "abc", "--db", db}, "--run: 'abc' is not a whole number");
    expect_bad_input({"replay", "--run", "0", "--db", db}, "--run");
    expect_bad_input({"replay", "--run", "777", "--db", db}, "no run with id 777");
    expect_bad_input(
        {"replay", "--run", std::to_string(run_id), "--csv", "/nonexistent-dir/x.csv", "--db", db},
        "/nonexistent-dir/x.csv");
    expect_bad_input({"replay", "7", "--db", db}, "unexpected argument '7'");
}

}  // namespace
}  // namespace talus::testing
