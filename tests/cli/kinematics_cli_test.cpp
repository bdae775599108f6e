// talus-cli ik, fk, workspace, singularities, rom: answers, "no" answers and every bad-input path.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace talus::testing {
namespace {

using nlohmann::json;

const std::string kPaperProfile = std::string(TALUS_RESOURCE_DIR) + "/devices/paper.json";

TEST(KinematicsCli, IkAnswersAValidPoseWithLengths) {
    const CliResult result = run_cli({"ik", "--pose", "0,0,0.265,0,10,5"});
    ASSERT_EQ(result.exit_status, 0) << result.err;
    const json out = json::parse(result.out);
    EXPECT_TRUE(out["valid"].get<bool>());
    EXPECT_EQ(out["lengths_m"].size(), 3u);
    EXPECT_TRUE(out["violations"].empty());
}

TEST(KinematicsCli, IkMethodsAgree) {
    const json geometric = json::parse(run_cli({"ik", "--pose", "0.01,-0.02,0.21,3,-12,7"}).out);
    const json screw =
        json::parse(run_cli({"ik", "--pose", "0.01,-0.02,0.21,3,-12,7", "--method", "screw"}).out);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(geometric["lengths_m"][i].get<double>(), screw["lengths_m"][i].get<double>(), 1e-12);
    }
}

TEST(KinematicsCli, IkUnreachablePoseIsANoWithTheBrokenLimits) {
    const CliResult result = run_cli({"ik", "--pose", "0,0,0.5,0,0,0"});
    EXPECT_EQ(result.exit_status, 1);
    const json out = json::parse(result.out);
    EXPECT_FALSE(out["valid"].get<bool>());
    ASSERT_EQ(out["violations"].size(), 3u);
    EXPECT_EQ(out["violations"][0]["limit"], "stroke_max");
}

TEST(KinematicsCli, IkBadInput) {
    expect_bad_input({"ik", "--pose", "0,0,0.2,0,0"}, "expected 6");
    expect_bad_input({"ik", "--pose", "0,0,nan,0,0,0"}, "not a finite number");
    expect_bad_input({"ik", "--pose", "0,0,abc,0,0,0"}, "not a number");
    expect_bad_input({"ik", "--pose", "0,0,0.2,0,0,0", "--method", "magic"}, "--method");
    expect_bad_input({"ik"}, "exactly one of");
    expect_bad_input({"ik", "--pose"}, "needs a value");
    expect_bad_input({"ik", "--pose", "0,0,0.2,0,0,0", "--posee", "1"}, "unknown option --posee");
    expect_bad_input({"ik", "--csv", "/nonexistent/poses.csv"}, "cannot read");
    expect_bad_input({"ik", "--pose", "0,0,0.2,0,0,0", "--profile", "/nonexistent.json"},
                     "cannot read device profile");
}

TEST(KinematicsCli, IkCsvAnswersEveryRowValidOrNot) {
    const std::string file =
        write_temp_file("poses.csv", "x,y,z,psi,theta,phi\n0,0,0.2,0,0,0\n0,0,0.9,0,0,0\n");
    const CliResult result = run_cli({"ik", "--csv", file});
    ASSERT_EQ(result.exit_status, 0) << result.err;
    EXPECT_NE(result.out.find("l1,l2,l3,valid\n"), std::string::npos);
    EXPECT_NE(result.out.find(",true\n"), std::string::npos);
    EXPECT_NE(result.out.find(",false\n"), std::string::npos);
}

TEST(KinematicsCli, IkCsvMalformedRowNamesTheLine) {
    const std::string file = write_temp_file("bad.csv", "0,0,0.2,0,0,0\n0,0,0.2,0,zero,0\n");
    expect_bad_input({"ik", "--csv", file}, "line 2");
}

TEST(KinematicsCli, FkRoundTripsIk) {
    // The default device's pivot is 0.265 m above the base (resources/devices/default.json).
    const json ik = json::parse(run_cli({"ik", "--pose", "0,0,0.265,4,15,-6"}).out);
    const std::vector<double> l = ik["lengths_m"].get<std::vector<double>>();
    const std::string lengths =
        std::to_string(l[0]) + "," + std::to_string(l[1]) + "," + std::to_string(l[2]);
    const CliResult fk = run_cli({"fk", "--lengths", lengths});
    ASSERT_EQ(fk.exit_status, 0) << fk.err;
    const json out = json::parse(fk.out);
    // std::to_string keeps 6 decimals (1 micrometre), so the angles agree to about a hundredth of a degree.
    EXPECT_NEAR(out["pose"]["psi_deg"].get<double>(), 4.0, 0.02);
    EXPECT_NEAR(out["pose"]["theta_deg"].get<double>(), 15.0, 0.02);
    EXPECT_NEAR(out["pose"]["phi_deg"].get<double>(), -6.0, 0.02);
    EXPECT_GT(out["iterations"].get<int>(), 0);
}

TEST(KinematicsCli, FkAnswersAndFails) {
    const CliResult unreachable = run_cli({"fk", "--lengths", "0.01,0.9,0.01"});
    EXPECT_EQ(unreachable.exit_status, 1);
    EXPECT_FALSE(json::parse(unreachable.out)["converged"].get<bool>());
    EXPECT_FALSE(unreachable.err.empty());
}

TEST(KinematicsCli, FkBadInput) {
    expect_bad_input({"fk"}, "--lengths");
    expect_bad_input({"fk", "--lengths", "0.2,0.2"}, "expected 3");
    expect_bad_input({"fk", "--lengths", "0.2,-0.2,0.2"}, "positive");
    expect_bad_input({"fk", "--lengths", "0.2,inf,0.2"}, "finite");
}

TEST(KinematicsCli, WorkspaceOrientationShape) {
    const CliResult result = run_cli({"workspace", "--kind", "orientation", "--samples", "31"});
    ASSERT_EQ(result.exit_status, 0) << result.err;
    const json out = json::parse(result.out);
    EXPECT_EQ(out["kind"], "orientation");
    EXPECT_EQ(out["samples"], 31);
    EXPECT_GT(out["reachable"].get<long>(), 0);
    for (const char* axis : {"psi", "theta", "phi"}) {
        EXPECT_LE(out["axes"][axis]["min"].get<double>(), out["axes"][axis]["max"].get<double>());
    }
}

TEST(KinematicsCli, WorkspacePositionWritesCsv) {
    const std::string csv = write_temp_file("points.csv", "");
    const CliResult result = run_cli({"workspace", "--kind", "position", "--samples", "21", "--csv", csv});
    ASSERT_EQ(result.exit_status, 0) << result.err;
    const json out = json::parse(result.out);
    for (const char* axis : {"x", "y", "z"}) {
        EXPECT_TRUE(out["axes"].contains(axis));
    }
}

TEST(KinematicsCli, WorkspaceBadInput) {
    expect_bad_input({"workspace", "--kind", "volume"}, "--kind");
    expect_bad_input({"workspace", "--samples", "1"}, "--samples");
    expect_bad_input({"workspace", "--samples", "ten"}, "--samples");
    expect_bad_input({"workspace", "--csv", "/nonexistent/dir/out.csv", "--samples", "5"}, "cannot write");
}

TEST(KinematicsCli, SingularitiesReportsSetsAndMargin) {
    const CliResult result = run_cli({"singularities", "--step", "5"});
    ASSERT_EQ(result.exit_status, 0) << result.err;
    const json out = json::parse(result.out);
    EXPECT_EQ(out["angle_sets"]["sets"].size(), 64u);
    EXPECT_EQ(out["angle_sets"]["distinct_orientations"], 24);
    EXPECT_TRUE(out["clinical_range_margin"].contains("worst_condition_in_range"));
    expect_bad_input({"singularities", "--condition-bound", "0.5"}, "--condition-bound");
    expect_bad_input({"singularities", "--step", "0"}, "--step");
}

TEST(KinematicsCli, RomCoveredByDefaultNotByThePaper) {
    const CliResult ours = run_cli({"rom"});
    EXPECT_EQ(ours.exit_status, 0) << ours.out;
    EXPECT_TRUE(json::parse(ours.out)["covered"].get<bool>());
    const CliResult paper = run_cli({"rom", "--profile", kPaperProfile});
    EXPECT_EQ(paper.exit_status, 1);
    const json out = json::parse(paper.out);
    EXPECT_FALSE(out["covered"].get<bool>());
    EXPECT_TRUE(out.contains("first_unreachable"));
}

TEST(KinematicsCli, RomChecksBothFeetUnlessToldWhich) {
    const json both = json::parse(run_cli({"rom", "--step", "5"}).out);
    EXPECT_EQ(both["side"], "both");
    EXPECT_TRUE(both["foot_reported"] == "left" || both["foot_reported"] == "right") << both;
    // The range is given as the foot's whichever foot is reported: eversion -10..20, not the left's mirror.
    EXPECT_EQ(both["range_deg"]["eversion"], json::parse("[-10, 20]"));
    for (const char* side : {"left", "right"}) {
        const CliResult one = run_cli({"rom", "--step", "5", "--side", side});
        ASSERT_EQ(one.exit_status, 0) << one.out << one.err;
        EXPECT_EQ(json::parse(one.out)["side"], side);
    }
    // The two feet take different legs to their ends: the stroke to spare differs.
    EXPECT_NE(json::parse(run_cli({"rom", "--step", "5", "--side", "left"}).out)["min_stroke_spare_m"],
              json::parse(run_cli({"rom", "--step", "5", "--side", "right"}).out)["min_stroke_spare_m"]);
    expect_bad_input({"rom", "--side", "up"}, "--side must be left or right, got 'up'");
}

TEST(KinematicsCli, MalformedProfilesAreNamed) {
    expect_bad_input({"rom", "--profile", write_temp_file("broken.json", "{\"name\": ")}, "not valid JSON");
    expect_bad_input({"rom", "--profile", write_temp_file("missing.json", R"({"name": "x"})")},
                     "base_radius_m");
    const std::string base =
        R"("name": "x", "base_radius_m": 0.1, "platform_radius_m": 0.1, "pivot_height_m": 0.2)";
    expect_bad_input(
        {"rom", "--profile",
         write_temp_file("stroke.json", "{" + base + R"(, "stroke_min_m": 0.3, "stroke_max_m": 0.2})")},
        "stroke_min_m");
    expect_bad_input(
        {"rom", "--profile",
         write_temp_file("unknown.json",
                         "{" + base + R"(, "stroke_min_m": 0.1, "stroke_max_m": 0.2, "colour": 1})")},
        "unknown field 'colour'");
    expect_bad_input(
        {"rom", "--profile",
         write_temp_file("negative.json", R"({"name": "x", "base_radius_m": -0.1, "platform_radius_m": 0.1,
                        "pivot_height_m": 0.2, "stroke_min_m": 0.1, "stroke_max_m": 0.2})")},
        "base_radius_m");
}

TEST(KinematicsCli, UnknownCommand) {
    const CliResult result = run_cli({"teleport"});
    EXPECT_EQ(result.exit_status, 2);
    EXPECT_NE(result.err.find("unknown command 'teleport'"), std::string::npos);
}

}  // namespace
}  // namespace talus::testing
