// Every numeric option of talus-cli goes through one strict parser: decimal only (an optional sign, digits,
// an optional fraction and exponent), no hexadecimal, no inf or nan, no surrounding space, no empty list
// items; the message names the option and the item.
#include <cstdio>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace talus::testing {
namespace {

const std::string kTemplate = std::string(TALUS_RESOURCE_DIR) + "/protocols/lateral-sprain-2-mobility.json";

void expect_refused(const std::vector<std::string>& words, const std::vector<std::string>& named) {
    const CliResult result = run_cli(words);
    EXPECT_EQ(result.exit_status, 2) << result.err << result.out;
    for (const std::string& part : named) {
        EXPECT_NE(result.err.find(part), std::string::npos)
            << "stderr should name '" << part << "', got: " << result.err;
    }
    EXPECT_TRUE(result.out.empty()) << result.out;
}

std::vector<std::string> ik_pose(const std::string& pose) {
    return {"ik", "--pose", pose};
}

TEST(NumberOptions, HexadecimalIsRefused) {
    expect_refused(ik_pose("0x0,0,0.265,0,0,0"), {"--pose", "'0x0'"});
    expect_refused(ik_pose("0,0,0x1p-2,0,0,0"), {"--pose", "'0x1p-2'"});
    expect_refused({"rom", "--step", "0x1"}, {"--step", "'0x1'"});
    expect_refused({"expand", kTemplate, "--rate", "0x64"}, {"--rate", "'0x64'"});
}

TEST(NumberOptions, SurroundingSpaceIsRefused) {
    expect_refused(ik_pose(" 0,0,0.265,0,0,0"), {"--pose", "item 1", "' 0'"});
    expect_refused(ik_pose("0, 0,0.265,0,0,0"), {"--pose", "item 2", "' 0'"});
    expect_refused(ik_pose("0,0,0.265,0,0,0 "), {"--pose", "item 6", "'0 '"});
    expect_refused({"rom", "--step", " 1"}, {"--step", "' 1'"});
    expect_refused({"rom", "--step", "1\n"}, {"--step"});
}

TEST(NumberOptions, EmptyItemsAreRefused) {
    expect_refused(ik_pose("0,,0.265,0,0,0"), {"--pose", "item 2 is empty"});
    expect_refused(ik_pose(",0,0,0.265,0,0"), {"--pose", "item 1 is empty"});
    expect_refused(ik_pose("0,0,0.265,0,0,"), {"--pose", "item 6 is empty"});
    expect_refused(ik_pose(""), {"--pose", "empty"});
    expect_refused({"rom", "--step", ""}, {"--step", "empty"});
}

TEST(NumberOptions, InfinityAndNanAreRefusedInEverySpelling) {
    for (const std::string word : {"inf", "-inf", "+INF", "infinity", "nan", "NaN", "nan(1)"}) {
        expect_refused(ik_pose("0,0," + word + ",0,0,0"),
                       {"--pose", "'" + word + "'", "not a finite number"});
    }
    expect_refused(ik_pose("0,0,1e999,0,0,0"), {"--pose", "'1e999'", "out of range"});
}

TEST(NumberOptions, OtherJunkIsRefusedWithTheItem) {
    for (const char* word : {"1..2", "1e", "1e+", "--1", "+-1", "1,5e2.0", "e5", ".", "+", "1_000", "١"}) {
        const CliResult result = run_cli({"rom", "--step", std::string(word)});
        EXPECT_EQ(result.exit_status, 2) << word << ": " << result.err;
        EXPECT_NE(result.err.find("--step"), std::string::npos) << result.err;
    }
}

TEST(NumberOptions, DecimalSpellingsAreAccepted) {
    const CliResult plain = run_cli(ik_pose("0,0,0.265,0,10,5"));
    ASSERT_EQ(plain.exit_status, 0) << plain.err;
    for (const char* pose :
         {"+0,-0,0.265,0,10,5", "0.,0,.265,0,10,5", "0,0,2.65e-1,0,1E1,5", "0,0,265E-3,0,10,+5.0e0"}) {
        const CliResult result = run_cli(ik_pose(pose));
        ASSERT_EQ(result.exit_status, 0) << pose << ": " << result.err;
        EXPECT_EQ(nlohmann::json::parse(result.out)["lengths_m"],
                  nlohmann::json::parse(plain.out)["lengths_m"])
            << pose;
    }
}

TEST(NumberOptions, WholeNumbersAreDecimalToo) {
    const std::string db = fresh_db("numbers.sqlite");
    expect_refused({"patients", "add", "--code", "N-1", "--birth-year", "0x7d1", "--db", db},
                   {"--birth-year", "'0x7d1'"});
    expect_refused({"patients", "add", "--code", "N-1", "--birth-year", " 2001", "--db", db},
                   {"--birth-year", "' 2001'"});
    expect_refused({"patients", "add", "--code", "N-1", "--birth-year", "2001.5", "--db", db},
                   {"--birth-year", "not a whole number"});
    expect_refused({"replay", "--run", "0x1", "--db", db}, {"--run", "'0x1'"});
    expect_refused({"replay", "--run", "99999999999999999999999", "--db", db}, {"--run", "out of range"});
    const CliResult added =
        run_cli({"patients", "add", "--code", "N-1", "--birth-year", "+2001", "--db", db});
    ASSERT_EQ(added.exit_status, 0) << added.err;
    EXPECT_EQ(nlohmann::json::parse(added.out)["birth_year"], 2001);
}

TEST(NumberOptions, TheRomOfAnAssessmentIsParsedStrictly) {
    const std::string db = fresh_db("rom-numbers.sqlite");
    ASSERT_EQ(run_cli({"patients", "add", "--code", "R-1", "--db", db}).exit_status, 0);
    expect_refused({"patients", "assess", "--code", "R-1", "--rom", "0x10,20,-5,5,-5,5", "--db", db},
                   {"--rom", "item 1", "'0x10'"});
    expect_refused({"patients", "assess", "--code", "R-1", "--rom", " 1,2,-5,5,-5,5", "--db", db},
                   {"--rom", "item 1", "' 1'"});
    expect_refused({"patients", "assess", "--code", "R-1", "--rom", "1,2,-5,,-5,5", "--db", db},
                   {"--rom", "item 4 is empty"});
    expect_refused({"validate", kTemplate, "--patient-rom", "-5,5,-5,8,-5,0x5"},
                   {"--patient-rom", "item 6", "'0x5'"});
    // Nothing was recorded by the refused commands.
    const CliResult progress = run_cli({"patients", "progress", "--code", "R-1", "--db", db});
    ASSERT_EQ(progress.exit_status, 0) << progress.err;
    EXPECT_TRUE(nlohmann::json::parse(progress.out)["assessments"].empty());
}

}  // namespace
}  // namespace talus::testing
