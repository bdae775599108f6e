// talus-cli patients pain, pain-rule and cait, and what patients progress says of them: ratings 0-10 for a
// run of the patient only, a stop rule 1-10 or none, CAIT answers as each item's scores, every bad input
// refused naming what is wrong.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "support/store_fixtures.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::testing {
namespace {

using nlohmann::json;

TEST(PainCli, PainBeforeAndAfterAreRecordedForARunAndListedInProgress) {
    const std::string db = fresh_db("pain.sqlite");
    const std::int64_t run_id = database_with_finished_run(std::filesystem::path(db), "P-9", 50);
    const std::string run = std::to_string(run_id);
    const CliResult before =
        run_cli({"patients", "pain", "--code", "P-9", "--run", run, "--before", "3", "--db", db});
    ASSERT_EQ(before.exit_status, 0) << before.err;
    EXPECT_EQ(json::parse(before.out)["pain_before"], 3);
    EXPECT_TRUE(json::parse(before.out)["pain_after"].is_null());
    const CliResult after =
        run_cli({"patients", "pain", "--code", "P-9", "--run", run, "--after", "5", "--db", db});
    ASSERT_EQ(after.exit_status, 0) << after.err;
    EXPECT_EQ(json::parse(after.out)["pain_before"], 3);  // kept
    EXPECT_EQ(json::parse(after.out)["pain_after"], 5);

    const CliResult progress = run_cli({"patients", "progress", "--code", "P-9", "--db", db});
    ASSERT_EQ(progress.exit_status, 0) << progress.err;
    const json out = json::parse(progress.out);
    ASSERT_EQ(out["runs"].size(), 1u);
    EXPECT_EQ(out["runs"][0]["pain_before"], 3);
    EXPECT_EQ(out["runs"][0]["pain_after"], 5);
    EXPECT_TRUE(out["runs"][0]["pain_events"].is_array());
    EXPECT_TRUE(out["pain_stop_rule"].is_null());
    EXPECT_TRUE(out["cait"].empty());
}

TEST(PainCli, PainIsRefusedOutsideTheScaleWithoutARatingAndForAnotherPatientsRun) {
    const std::string db = fresh_db("pain-refused.sqlite");
    const std::int64_t run_id = database_with_finished_run(std::filesystem::path(db), "P-9", 50);
    const std::string run = std::to_string(run_id);
    ASSERT_EQ(run_cli({"patients", "add", "--code", "P-10", "--db", db}).exit_status, 0);
    expect_bad_input({"patients", "pain", "--code", "P-9", "--run", run, "--before", "11", "--db", db},
                     "--before (pain, the numeric rating scale)");
    expect_bad_input({"patients", "pain", "--code", "P-9", "--run", run, "--after", "-1", "--db", db},
                     "--after");
    expect_bad_input({"patients", "pain", "--code", "P-9", "--run", run, "--before", "2.5", "--db", db},
                     "--before");
    expect_bad_input({"patients", "pain", "--code", "P-9", "--run", run, "--db", db},
                     "--before N, --after N");
    expect_bad_input({"patients", "pain", "--code", "P-9", "--before", "2", "--db", db},
                     "--run ID is required");
    expect_bad_input({"patients", "pain", "--code", "P-10", "--run", run, "--before", "2", "--db", db},
                     "is patient P-9's, not P-10's");
    expect_bad_input({"patients", "pain", "--code", "P-9", "--run", "999", "--before", "2", "--db", db},
                     "no run with id 999");
    const sessions::SessionStore store(db);
    EXPECT_FALSE(store.pain_ratings(run_id).before);
}

TEST(PainCli, TheStopRuleIsSetClearedAndRangeChecked) {
    const std::string db = fresh_db("pain-rule.sqlite");
    database_with_finished_run(std::filesystem::path(db), "P-9", 10);
    const CliResult set = run_cli({"patients", "pain-rule", "--code", "P-9", "--stop-at", "7", "--db", db});
    ASSERT_EQ(set.exit_status, 0) << set.err;
    EXPECT_EQ(json::parse(set.out)["pain_stop_rule"], 7);
    EXPECT_EQ(
        json::parse(run_cli({"patients", "progress", "--code", "P-9", "--db", db}).out)["pain_stop_rule"], 7);
    expect_bad_input({"patients", "pain-rule", "--code", "P-9", "--stop-at", "0", "--db", db}, "--stop-at");
    expect_bad_input({"patients", "pain-rule", "--code", "P-9", "--db", db},
                     "--stop-at N (1-10) or --stop-at none");
    const CliResult cleared =
        run_cli({"patients", "pain-rule", "--code", "P-9", "--stop-at", "none", "--db", db});
    ASSERT_EQ(cleared.exit_status, 0) << cleared.err;
    EXPECT_TRUE(json::parse(cleared.out)["pain_stop_rule"].is_null());
}

TEST(PainCli, CaitTakesEachItemsScoreAndProgressListsItsDateSideScoreAndAnswers) {
    const std::string db = fresh_db("cait.sqlite");
    database_with_finished_run(std::filesystem::path(db), "P-9", 10);
    const CliResult recorded = run_cli({"patients", "cait", "--code", "P-9", "--side", "left", "--answers",
                                        "4,3,2,1,1,2,2,1,3", "--db", db});
    ASSERT_EQ(recorded.exit_status, 0) << recorded.err;
    const json out = json::parse(recorded.out);
    EXPECT_EQ(out["score"], 19);
    EXPECT_EQ(out["side"], "left");
    EXPECT_TRUE(out["instability_suggested"].get<bool>());

    const json progress = json::parse(run_cli({"patients", "progress", "--code", "P-9", "--db", db}).out);
    ASSERT_EQ(progress["cait"].size(), 1u);
    EXPECT_EQ(progress["cait"][0]["side"], "left");
    EXPECT_EQ(progress["cait"][0]["score"], 19);
    EXPECT_EQ(progress["cait"][0]["answers"], json({4, 3, 2, 1, 1, 2, 2, 1, 3}));
    EXPECT_FALSE(progress["cait"][0]["date"].get<std::string>().empty());
}

TEST(PainCli, CaitRefusesAScoreAnItemDoesNotHaveTooFewAnswersAndNoSide) {
    const std::string db = fresh_db("cait-refused.sqlite");
    database_with_finished_run(std::filesystem::path(db), "P-9", 10);
    expect_bad_input(
        {"patients", "cait", "--code", "P-9", "--side", "left", "--answers", "5,4,3,3,3,3,4,3,3", "--db", db},
        "item 5 (standing on one leg) scores 0 to 2; got 3");
    expect_bad_input(
        {"patients", "cait", "--code", "P-9", "--side", "left", "--answers", "5,4,3", "--db", db},
        "--answers");
    expect_bad_input({"patients", "cait", "--code", "P-9", "--side", "left", "--answers",
                      "5,4,3,3,2,3,4,3,2.5", "--db", db},
                     "item 9 must be a whole score");
    expect_bad_input({"patients", "cait", "--code", "P-9", "--answers", "5,4,3,3,2,3,4,3,3", "--db", db},
                     "--side left|right is required");
    expect_bad_input(
        {"patients", "cait", "--code", "P-9", "--side", "both", "--answers", "5,4,3,3,2,3,4,3,3", "--db", db},
        "--side must be left or right");
    expect_bad_input({"patients", "cait", "--code", "P-9", "--side", "left", "--db", db},
                     "--answers s1,...,s9");
}

}  // namespace
}  // namespace talus::testing
