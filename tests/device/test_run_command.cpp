// talus-cli run as a user runs it: exit codes, the outcome JSON, SIGINT and SIGKILL.
#include <gtest/gtest.h>

#include <signal.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "talus/sessions/plan_json.hpp"
#include "test_support.hpp"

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
            store.add_patient(patient);
        }
        write_plan(testing::short_plan(1));
    }
    void TearDown() override { std::filesystem::remove_all(directory); }

    void write_plan(const sessions::SessionPlan& plan) {
        std::ofstream(plan_file = directory / "plan.json") << sessions::plan_to_json(plan);
    }

    std::unique_ptr<testing::Child> run(const std::vector<std::string>& extra) {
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
}

TEST_F(RunCommandTest, BadInputIsExitTwoAndStartsNoRun) {
    EXPECT_EQ(run({})->wait(), 2);  // no --patient
    EXPECT_NE(log().find("--patient"), std::string::npos);
    EXPECT_EQ(run({"--patient", "NOBODY"})->wait(), 2);
    EXPECT_NE(log().find("NOBODY"), std::string::npos);
    EXPECT_EQ(run({"--patient", "P-7", "--device", "usb"})->wait(), 2);
    EXPECT_EQ(run({"--patient", "P-7", "--time-scale", "nan"})->wait(), 2);
    EXPECT_EQ(run({"--patient", "P-7", "--devcie", "sim"})->wait(), 2);
    sessions::SessionPlan too_far = testing::short_plan(1);
    too_far.exercises[0].to_deg = 80.0;  // far beyond the stroke and the clinical range
    write_plan(too_far);
    EXPECT_EQ(run({"--patient", "P-7"})->wait(), 2);
    EXPECT_NE(log().find("fails validation"), std::string::npos) << log();
    sessions::SessionStore store(database);
    EXPECT_TRUE(store.runs().empty());
}

TEST_F(RunCommandTest, SigintStopsCleanlyWithExitOne) {
    write_plan(testing::short_plan(4));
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
    write_plan(testing::short_plan(4));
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

}  // namespace
}  // namespace talus::device
