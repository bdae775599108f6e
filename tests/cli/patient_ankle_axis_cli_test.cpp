// talus-cli patients add --ankle-axis-height-cm and patients edit: the patient's own ankle axis height in
// centimetres, kept in metres, cleared with "profile", every bad value refused naming the option.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace talus::testing {
namespace {

using nlohmann::json;

TEST(PatientAnkleAxisCli, AddedInCentimetresEditedAndCleared) {
    const std::string db = fresh_db("ankle-axis-cli.sqlite");
    const CliResult added =
        run_cli({"patients", "add", "--code", "P-1", "--ankle-axis-height-cm", "7.5", "--db", db});
    ASSERT_EQ(added.exit_status, 0) << added.err;
    EXPECT_DOUBLE_EQ(json::parse(added.out)["ankle_axis_height_m"].get<double>(), 0.075);
    const CliResult plain = run_cli({"patients", "add", "--code", "P-2", "--db", db});
    ASSERT_EQ(plain.exit_status, 0) << plain.err;
    EXPECT_TRUE(json::parse(plain.out)["ankle_axis_height_m"].is_null());

    const CliResult edited =
        run_cli({"patients", "edit", "--code", "P-2", "--ankle-axis-height-cm", "9", "--db", db});
    ASSERT_EQ(edited.exit_status, 0) << edited.err;
    EXPECT_DOUBLE_EQ(json::parse(edited.out)["ankle_axis_height_m"].get<double>(), 0.09);
    const CliResult cleared =
        run_cli({"patients", "edit", "--code", "P-1", "--ankle-axis-height-cm", "profile", "--db", db});
    ASSERT_EQ(cleared.exit_status, 0) << cleared.err;
    EXPECT_TRUE(json::parse(cleared.out)["ankle_axis_height_m"].is_null());
    const json listed = json::parse(run_cli({"patients", "list", "--db", db}).out);
    ASSERT_EQ(listed.size(), 2u);
    EXPECT_TRUE(listed[0]["ankle_axis_height_m"].is_null());
    EXPECT_DOUBLE_EQ(listed[1]["ankle_axis_height_m"].get<double>(), 0.09);
}

TEST(PatientAnkleAxisCli, BadHeightsAndAnEditWithNothingToChangeAreRefused) {
    const std::string db = fresh_db("ankle-axis-cli-bad.sqlite");
    ASSERT_EQ(run_cli({"patients", "add", "--code", "P-1", "--db", db}).exit_status, 0);
    for (const char* bad : {"0", "-3", "31", "eight", "1e400", "nan"}) {
        expect_bad_input({"patients", "edit", "--code", "P-1", "--ankle-axis-height-cm", bad, "--db", db},
                         "--ankle-axis-height-cm");
        expect_bad_input({"patients", "add", "--code", "P-9", "--ankle-axis-height-cm", bad, "--db", db},
                         "--ankle-axis-height-cm");
    }
    expect_bad_input({"patients", "edit", "--code", "P-1", "--db", db}, "--ankle-axis-height-cm");
    expect_bad_input({"patients", "edit", "--code", "NOBODY", "--ankle-axis-height-cm", "8", "--db", db},
                     "NOBODY");
    // Nothing refused was written.
    const json listed = json::parse(run_cli({"patients", "list", "--db", db}).out);
    ASSERT_EQ(listed.size(), 1u);
    EXPECT_TRUE(listed[0]["ankle_axis_height_m"].is_null());
}

}  // namespace
}  // namespace talus::testing
