// talus-cli run as a user runs it: exit codes, the outcome JSON, SIGINT, SIGTERM, SIGHUP, SIGQUIT and
// SIGKILL.
#include <signal.h>

#include <algorithm>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/child_process.hpp"
#include "support/plans.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::device {
namespace {

class RunCommandTest : public ::testing::Test {
  protected:
    std::filesystem::path directory;
    std::filesystem::path database;
    std::filesystem::path plan_file;

    void SetUp() override {
        directory =
            std::filesystem::temp_directory_path() /
            ("talus-run-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
             "-" + std::to_string(::getpid()));
        std::filesystem::remove_all(directory);
        std::filesystem::create_directories(directory);
        database = directory / "talus.sqlite";
        {
            sessions::SessionStore store(database);
            sessions::NewPatient patient;
            patient.code = "P-7";
            patient.injured_side = sessions::Side::kRight;
            store.add_patient(patient);
            sessions::NewPatient no_side;
            no_side.code = "P-8";  // no injured side recorded: a run must be told the foot
            store.add_patient(no_side);
        }
        write_plan(testing::dorsiflexion_sweep_plan(1));
    }
    void TearDown() override { std::filesystem::remove_all(directory); }

    void write_plan(const sessions::SessionPlan& plan) {
        std::ofstream(plan_file = directory / "plan.json") << sessions::plan_to_json(plan);
    }

    /// With the pre-session checklist answered (strapped, limits confirmed, pain before 2), as every run
    /// needs; run_as_given() passes only `extra`.
    std::unique_ptr<testing::Child> run(const std::vector<std::string>& extra) {
        std::vector<std::string> arguments = extra;
        for (const char* word : {"--strapped", "--limits-confirmed", "--pain-before", "2"}) {
            arguments.emplace_back(word);
        }
        return run_as_given(arguments);
    }
    std::unique_ptr<testing::Child> run_as_given(const std::vector<std::string>& extra) {
        std::vector<std::string> arguments{"run", plan_file.string(), "--db", database.string()};
        arguments.insert(arguments.end(), extra.begin(), extra.end());
        return std::make_unique<testing::Child>(TALUS_CLI_PATH, arguments, directory / "cli.log");
    }
    std::string log() const {
        std::ifstream in(directory / "cli.log");
        return {std::istreambuf_iterator<char>(in), {}};
    }
};

TEST_F(RunCommandTest, CompletesOnTheSimulatedDeviceAndPrintsTheOutcome) {
    auto cli = run({"--patient", "P-7", "--time-scale", "4"});
    const std::string out = cli->read_rest();
    ASSERT_EQ(cli->wait(), 0) << log();
    const nlohmann::json outcome = nlohmann::json::parse(out);
    EXPECT_EQ(outcome["outcome"], "completed");
    EXPECT_GT(outcome["setpoints_sent"].get<int>(), 100);
    EXPECT_EQ(outcome["samples_logged"], outcome["setpoints_sent"]);
    EXPECT_NE(log().find("100.0%"), std::string::npos) << log();
    EXPECT_NE(log().find("exercise 1"), std::string::npos) << log();
    sessions::SessionStore store(database);
    const auto runs = store.runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].outcome, sessions::RunOutcome::kCompleted);
    EXPECT_EQ(runs[0].side, kinematics::FootSide::kRight);  // the patient's recorded side
}

TEST_F(RunCommandTest, TheFootGivenWithSideIsTheOneTheRunIsMirroredForAndLogged) {
    auto cli = run({"--patient", "P-8", "--side", "left", "--time-scale", "4"});
    cli->read_rest();
    ASSERT_EQ(cli->wait(), 0) << log();
    sessions::SessionStore store(database);
    const auto runs = store.runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].side, kinematics::FootSide::kLeft);
    bool said = false;
    for (const auto& stored : store.events(runs[0].id)) {
        said = said || stored.event.message.find("Foot on the platform: left") != std::string::npos;
    }
    EXPECT_TRUE(said);
}

TEST_F(RunCommandTest, SpeedStartsTheRunAtAFractionOfThePlansSpeed) {
    auto full = run({"--patient", "P-7", "--time-scale", "8"});
    const nlohmann::json at_full = nlohmann::json::parse(full->read_rest());
    ASSERT_EQ(full->wait(), 0) << log();
    auto half = run({"--patient", "P-7", "--time-scale", "8", "--speed", "50"});
    const nlohmann::json at_half = nlohmann::json::parse(half->read_rest());
    ASSERT_EQ(half->wait(), 0) << log();
    EXPECT_NE(log().find("at 50 % of the plan's speed"), std::string::npos) << log();
    EXPECT_EQ(at_full["speed_percent"], 100);
    EXPECT_EQ(at_half["speed_percent"], 50);
    EXPECT_EQ(at_half["outcome"], "completed");
    // The same plan, twice the setpoints (give or take the lead-in glide, the same at any speed).
    const double plan_setpoints = at_full["plan_duration_s"].get<double>() * 100.0;
    EXPECT_NEAR(at_half["setpoints_sent"].get<double>() - at_full["setpoints_sent"].get<double>(),
                plan_setpoints, 0.03 * plan_setpoints);
    sessions::SessionStore store(database);
    const auto runs = store.runs();
    ASSERT_EQ(runs.size(), 2u);
    const std::int64_t later = std::max(runs[0].id, runs[1].id);
    bool logged = false;
    for (const auto& stored : store.events(later)) {
        logged = logged || (stored.event.kind == sessions::EventKind::kSpeed &&
                            stored.event.message.find("50 %") != std::string::npos);
    }
    EXPECT_TRUE(logged);
}

TEST_F(RunCommandTest, BadInputIsExitTwoAndStartsNoRun) {
    EXPECT_EQ(run({})->wait(), 2);  // no --patient
    EXPECT_NE(log().find("--patient"), std::string::npos);
    EXPECT_EQ(run({"--patient", "NOBODY"})->wait(), 2);
    EXPECT_NE(log().find("NOBODY"), std::string::npos);
    EXPECT_EQ(run({"--patient", "P-7", "--device", "usb"})->wait(), 2);
    EXPECT_EQ(run({"--patient", "P-7", "--time-scale", "nan"})->wait(), 2);
    EXPECT_EQ(run({"--patient", "P-7", "--devcie", "sim"})->wait(), 2);
    EXPECT_EQ(run({"--patient", "P-8"})->wait(), 2);
    EXPECT_NE(log().find("no injured side recorded: give --side left|right"), std::string::npos) << log();
    for (const char* speed : {"24", "101", "50.5", "fast", "-50", ""}) {
        EXPECT_EQ(run({"--patient", "P-7", "--speed", speed})->wait(), 2) << speed;
        EXPECT_NE(log().find("--speed"), std::string::npos) << log();
    }
    EXPECT_EQ(run({"--patient", "P-7", "--side", "both"})->wait(), 2);
    EXPECT_NE(log().find("--side must be left or right, got 'both'"), std::string::npos) << log();
    sessions::SessionPlan too_far = testing::dorsiflexion_sweep_plan(1);
    too_far.exercises[0].to_deg = 80.0;  // far beyond the stroke and the clinical range
    write_plan(too_far);
    EXPECT_EQ(run({"--patient", "P-7"})->wait(), 2);
    EXPECT_NE(log().find("fails validation"), std::string::npos) << log();
    sessions::SessionStore store(database);
    EXPECT_TRUE(store.runs().empty());
}

TEST_F(RunCommandTest, WithoutTheChecklistNoRunStartsAndTheMessageNamesWhatIsMissing) {
    EXPECT_EQ(run_as_given({"--patient", "P-7", "--time-scale", "4"})->wait(), 2);
    for (const char* missing : {"--strapped", "--limits-confirmed", "--pain-before N"}) {
        EXPECT_NE(log().find(missing), std::string::npos) << log();
    }
    EXPECT_EQ(run_as_given({"--patient", "P-7", "--strapped", "--pain-before", "1"})->wait(), 2);
    EXPECT_NE(log().find("give --limits-confirmed"), std::string::npos) << log();
    EXPECT_EQ(
        run_as_given({"--patient", "P-7", "--strapped", "--limits-confirmed", "--pain-before", "11"})->wait(),
        2);
    EXPECT_NE(log().find("--pain-before"), std::string::npos) << log();
    sessions::SessionStore store(database);
    EXPECT_TRUE(store.runs().empty());
}

TEST_F(RunCommandTest, TheChecklistIsTheRunsFirstEventAndItsPainBeforeIsTheRuns) {
    auto cli = run_as_given(
        {"--patient", "P-7", "--time-scale", "4", "--strapped", "--limits-confirmed", "--pain-before", "3"});
    cli->read_rest();
    ASSERT_EQ(cli->wait(), 0) << log();
    sessions::SessionStore store(database);
    const auto runs = store.runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(store.pain_ratings(runs[0].id).before, 3);
    EXPECT_FALSE(store.pain_ratings(runs[0].id).after);
    const auto events = store.events(runs[0].id);
    ASSERT_FALSE(events.empty());
    EXPECT_NE(events.front().event.message.find("Pre-session checklist: foot on the platform confirmed: yes "
                                                "(right); foot strapped: yes; pain-free limits confirmed "
                                                "today: yes; pain before: 3/10."),
              std::string::npos)
        << events.front().event.message;
}

TEST_F(RunCommandTest, PainBeforeThatReachesThePatientsStopRuleStartsNoRun) {
    {
        sessions::SessionStore store(database);
        store.set_pain_stop_rule(store.patient_by_code("P-7")->id, 6);
    }
    EXPECT_EQ(
        run_as_given({"--patient", "P-7", "--strapped", "--limits-confirmed", "--pain-before", "6"})->wait(),
        2);
    EXPECT_NE(log().find("already reaches the patient's stop rule (6)"), std::string::npos) << log();
    sessions::SessionStore store(database);
    EXPECT_TRUE(store.runs().empty());
}

TEST_F(RunCommandTest, SigintStopsCleanlyWithExitOne) {
    write_plan(testing::dorsiflexion_sweep_plan(4));
    auto cli = run({"--patient", "P-7", "--time-scale", "2"});
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    cli->signal(SIGINT);
    const std::string out = cli->read_rest();
    ASSERT_EQ(cli->wait(), 1) << log();
    EXPECT_EQ(nlohmann::json::parse(out)["outcome"], "stopped");
    sessions::SessionStore store(database);
    EXPECT_EQ(store.runs().at(0).outcome, sessions::RunOutcome::kStopped);
    EXPECT_EQ(store.integrity_check(), "ok");
}

TEST_F(RunCommandTest, SigkillMidRunLeavesAnIntactDatabase) {
    write_plan(testing::dorsiflexion_sweep_plan(4));
    std::string pty;
    const auto devsim = testing::start_devsim({}, directory / "devsim.log", pty);
    auto cli = run({"--patient", "P-7", "--device", "serial:" + pty});
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));
    cli->signal(SIGKILL);
    EXPECT_EQ(cli->wait(), 128 + SIGKILL);
    sessions::SessionStore store(database);
    EXPECT_EQ(store.integrity_check(), "ok");
    const auto runs = store.runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_FALSE(runs[0].outcome);  // interrupted: no outcome, but everything committed is there
    EXPECT_GT(store.sample_count(runs[0].id), 50);
}

TEST_F(RunCommandTest, TimeScaleIsRefusedWithAnyDeviceButTheSimulatedOne) {
    // A real device moves in real time: ten times faster setpoints than the limiter's speed check assumed.
    EXPECT_EQ(run({"--patient", "P-7", "--device", "serial:/dev/null", "--time-scale", "10"})->wait(), 2)
        << log();
    EXPECT_NE(log().find("--time-scale"), std::string::npos) << log();
    sessions::SessionStore store(database);
    EXPECT_TRUE(store.runs().empty());
}

TEST_F(RunCommandTest, TheFirstInterruptEndsARunAgainstADeviceThatRepeatsAnOldAnswer) {
    // The pty peer acknowledges one old frame over and over from 1 s on. The old host waited for answers
    // forever at the plan's end ("100.0% ... playing"), and its first Ctrl-C waited on the same.
    std::string pty;
    const auto devsim = testing::start_devsim({"--fault", "ack-stale@1"}, directory / "devsim.log", pty);
    auto cli = run({"--patient", "P-7", "--device", "serial:" + pty});
    // Interrupted once the plan has been played (or sooner, when the run has already ended by itself).
    const auto played_by = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (log().find("100.0%") == std::string::npos && std::chrono::steady_clock::now() < played_by &&
           !cli->wait_for(std::chrono::milliseconds(20))) {
    }
    cli->signal(SIGINT);
    // The bound (docs/device-safety.md): watchdog bound + the glide to neutral + 1 s, here under 3 s; the
    // rest is room for a busy machine. Beyond it the run is taken to hang.
    const std::optional<int> status = cli->wait_for(std::chrono::seconds(5));
    if (!status) {
        cli->signal(SIGKILL);
    }
    ASSERT_TRUE(status) << "talus-cli run did not end within 5 s of the first SIGINT\n" << log();
    EXPECT_EQ(*status, 1) << log();
    const nlohmann::json outcome = nlohmann::json::parse(cli->read_rest());
    EXPECT_NE(outcome["outcome"], "completed") << log();
    sessions::SessionStore store(database);
    ASSERT_EQ(store.runs().size(), 1u);
    EXPECT_TRUE(store.runs()[0].outcome);
    EXPECT_NE(*store.runs()[0].outcome, sessions::RunOutcome::kCompleted);
}

TEST_F(RunCommandTest, TheFirstInterruptEndsARunOnARealTimeDeviceWithinTheBound) {
    write_plan(testing::dorsiflexion_sweep_plan(4));
    std::string pty;
    const auto devsim = testing::start_devsim({}, directory / "devsim.log", pty);
    auto cli = run({"--patient", "P-7", "--device", "serial:" + pty});
    const auto playing_by = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (log().find("repetition 2") == std::string::npos && std::chrono::steady_clock::now() < playing_by) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    cli->signal(SIGINT);
    // The ramp to a hold (0.6 s), the glide to neutral from at most 15 degrees at 20 deg/s (1.2 s) and 1 s:
    // under 3 s, the rest is room for a busy machine.
    const std::optional<int> status = cli->wait_for(std::chrono::seconds(5));
    if (!status) {
        cli->signal(SIGKILL);
    }
    ASSERT_TRUE(status) << "talus-cli run did not end within 5 s of the first SIGINT\n" << log();
    EXPECT_EQ(*status, 1) << log();
    EXPECT_EQ(nlohmann::json::parse(cli->read_rest())["outcome"], "stopped") << log();
}

TEST_F(RunCommandTest, AFloodingDeviceFaultsTheRun) {
    std::string pty;
    const auto devsim = testing::start_devsim({"--fault", "flood@1"}, directory / "devsim.log", pty);
    auto cli = run({"--patient", "P-7", "--device", "serial:" + pty});
    const std::optional<int> status = cli->wait_for(std::chrono::seconds(30));
    if (!status) {
        cli->signal(SIGKILL);
    }
    ASSERT_TRUE(status) << log();
    EXPECT_EQ(*status, 1) << log();
    const nlohmann::json outcome = nlohmann::json::parse(cli->read_rest());
    EXPECT_EQ(outcome["outcome"], "device_fault") << outcome.dump();
    EXPECT_NE(outcome["reason"].get<std::string>().find("flood"), std::string::npos) << outcome.dump();
}

TEST_F(RunCommandTest, SigtermSighupAndSigquitAreAnEmergencyStopLoggedAsSuch) {
    // Their default ended talus-cli at once: the run had no outcome and a moving device was left to its own
    // host timeout.
    write_plan(testing::dorsiflexion_sweep_plan(4));
    const std::pair<int, std::string> signals[] = {
        {SIGTERM, "SIGTERM"}, {SIGHUP, "SIGHUP"}, {SIGQUIT, "SIGQUIT"}};
    for (const auto& [number, name] : signals) {
        SCOPED_TRACE(name);
        std::filesystem::remove(directory / "cli.log");  // each run's words alone
        auto cli = run({"--patient", "P-7", "--time-scale", "2"});
        const auto playing_by = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (log().find("repetition 1") == std::string::npos &&
               std::chrono::steady_clock::now() < playing_by &&
               !cli->wait_for(std::chrono::milliseconds(20))) {
        }
        cli->signal(number);
        const std::optional<int> status = cli->wait_for(std::chrono::seconds(5));
        if (!status) {
            cli->signal(SIGKILL);
        }
        ASSERT_TRUE(status) << "talus-cli run did not end within 5 s of the signal\n" << log();
        EXPECT_EQ(*status, 1) << log();
        EXPECT_EQ(nlohmann::json::parse(cli->read_rest())["outcome"], "emergency_stop") << log();
        EXPECT_NE(log().find(name + ": emergency stop"), std::string::npos) << log();
        sessions::SessionStore store(database);
        const auto runs = store.runs();
        ASSERT_FALSE(runs.empty());
        const auto latest = std::max_element(runs.begin(), runs.end(),
                                             [](const auto& a, const auto& b) { return a.id < b.id; });
        EXPECT_EQ(latest->outcome, sessions::RunOutcome::kEmergencyStop);
    }
}

}  // namespace
}  // namespace talus::device
