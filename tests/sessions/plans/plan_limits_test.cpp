// The bounds of a plan: every number in a documented range, the whole plan at most 4 hours, no duplicate
// keys, no nesting that could overflow the stack, no library text in a message.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/temp_paths.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::sessions {
namespace {

std::string plan_text(const std::string& exercises, const std::string& plan_fields = "") {
    return R"({"format": "talus-plan", "version": 1, "name": "p", )" + plan_fields +
           (plan_fields.empty() ? "" : ", ") + R"("exercises": [)" + exercises + "]}";
}

std::string dorsiflexion(const std::string& extra = "") {
    return R"({"movement": "dorsiflexion", "from_deg": -5, "to_deg": 10, "speed_deg_s": 10)" +
           (extra.empty() ? "" : ", " + extra) + "}";
}

/// Parsing (or, given a file, loading) fails with a PlanError at `path` whose message mentions each of
/// `mentions`, and no library's own words.
void expect_refused(const std::string& text, const std::string& path,
                    std::initializer_list<std::string> mentions) {
    try {
        parse_plan(text);
        ADD_FAILURE() << "accepted: " << text.substr(0, 300);
    } catch (const PlanError& error) {
        const std::string what = error.what();
        EXPECT_EQ(error.path(), path) << what;
        for (const std::string& word : mentions) {
            EXPECT_NE(what.find(word), std::string::npos) << "'" << word << "' not in: " << what;
        }
        EXPECT_EQ(what.find("json.exception"), std::string::npos) << what;
        EXPECT_EQ(what.find("bad_alloc"), std::string::npos) << what;
    }
}

std::string nested(char open, char close, int depth, const std::string& inside = "") {
    std::string text;
    for (int level = 0; level < depth; ++level) {
        text += open;
        if (open == '{') {
            text += "\"a\": ";
        }
    }
    text += inside.empty() ? "0" : inside;
    text.append(static_cast<std::size_t>(depth), close);
    return text;
}

TEST(PlanLimits, SpeedsBeyondTheirRangeAreRefusedNamingTheRange) {
    expect_refused(
        plan_text(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 2000})"),
        "exercises[0].speed_deg_s", {"0.1..120", "2000"});
    expect_refused(
        plan_text(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 1e308})"),
        "exercises[0].speed_deg_s", {"0.1..120"});
    expect_refused(plan_text(dorsiflexion(), R"("transition_speed_deg_s": 1e308)"), "transition_speed_deg_s",
                   {"0.1..120"});
    expect_refused(plan_text(dorsiflexion(), R"("transition_speed_deg_s": 1e-9)"), "transition_speed_deg_s",
                   {"0.1..120"});
    expect_refused(plan_text(dorsiflexion(R"("profile": "trapezoid", "accel_deg_s2": 1e308)")),
                   "exercises[0].accel_deg_s2", {"0.1..10000"});
}

TEST(PlanLimits, DurationsBeyondTheirRangeAreRefusedBeforeAnyConversion) {
    // 1e308 seconds became a one-tick hold: a double beyond the range of the tick counter.
    expect_refused(plan_text(dorsiflexion(R"("hold_s": 1e308)")), "exercises[0].hold_s", {"3600", "1e+308"});
    expect_refused(plan_text(dorsiflexion(R"("rest_s": 4000)")), "exercises[0].rest_s", {"3600"});
    expect_refused(plan_text(R"({"movement": "keyframes", "keyframes": [{"time_s": 0},
                                  {"theta_deg": 5, "time_s": 1e300}]})"),
                   "exercises[0].keyframes[1].time_s", {"14400"});
    expect_refused(plan_text(dorsiflexion(), R"("rate_hz": 1e308)"), "rate_hz", {"50..500"});
    expect_refused(plan_text(dorsiflexion(), R"("rate_hz": 5000)"), "rate_hz", {"50..500"});
    expect_refused(plan_text(dorsiflexion(), R"("warm_up": {"range_fraction": 1e-300})"),
                   "warm_up.range_fraction", {"[0.05, 1]"});
}

TEST(PlanLimits, WholeNumbersBeyondTheirRangeAreRefused) {
    expect_refused(plan_text(dorsiflexion(R"("repetitions": 18446744073709551615)")),
                   "exercises[0].repetitions", {"1..1000", "18446744073709551615"});
    expect_refused(plan_text(dorsiflexion(R"("repetitions": -9223372036854775808)")),
                   "exercises[0].repetitions", {"1..1000"});
    expect_refused(plan_text(dorsiflexion(R"("repetitions": 100000000000000000000000)")),
                   "exercises[0].repetitions", {"whole number"});
    expect_refused(plan_text(dorsiflexion(), R"("warm_up": {"repetitions": 5000})"), "warm_up.repetitions",
                   {"1..1000"});
}

TEST(PlanLimits, APlanLongerThanFourHoursIsRefused) {
    // 1000 repetitions of a 15 s hold at both ends: more than 8 hours.
    expect_refused(plan_text(dorsiflexion(R"("repetitions": 1000, "hold_s": 15)")), "exercises[0]",
                   {"4 hours"});
    // Four exercises of just over an hour each: it is the last one that goes beyond.
    const std::string hour = dorsiflexion(R"("rest_s": 3600)");
    expect_refused(plan_text(hour + ", " + hour + ", " + hour + ", " + hour), "exercises[3]", {"4 hours"});
    // Just under four hours is fine.
    const std::string long_hold = dorsiflexion(R"("rest_s": 3500)");
    EXPECT_NO_THROW(
        parse_plan(plan_text(long_hold + ", " + long_hold + ", " + long_hold + ", " + long_hold)));
}

TEST(PlanLimits, HandBuiltPlansMeetTheSameBounds) {
    SessionPlan plan = testing::single_exercise_plan(Movement::kDorsiflexion, 0, 10, 10);
    plan.exercises[0].hold_s = 1e308;
    EXPECT_THROW(check_plan(plan), PlanError);
    EXPECT_THROW(expand_plan(plan, kinematics::make_mechanism(testing::default_profile()),
                             kinematics::FootSide::kRight),
                 PlanError);
    plan.exercises[0].hold_s = 1;
    plan.rate_hz = 1e9;
    EXPECT_THROW(plan_duration_s(plan), PlanError);
}

TEST(PlanLimits, ArraysHaveABoundedLength) {
    std::string exercises = dorsiflexion();
    for (int i = 0; i < 1000; ++i) {
        exercises += ", " + dorsiflexion();
    }
    expect_refused(plan_text(exercises), "exercises", {"1001", "at most 1000"});
    std::string keyframes = R"({"time_s": 0})";
    for (int i = 1; i <= 10000; ++i) {
        keyframes += R"(, {"theta_deg": 1, "time_s": )" + std::to_string(i) + "}";
    }
    expect_refused(plan_text(R"({"movement": "keyframes", "keyframes": [)" + keyframes + "]}"),
                   "exercises[0].keyframes", {"10001", "at most 10000"});
}

TEST(PlanLimits, DuplicateKeysAreRefusedNamingKeyAndPath) {
    expect_refused(R"({"format": "talus-plan", "version": 1, "name": "p", "name": "q", "exercises": [)" +
                       dorsiflexion() + "]}",
                   "name", {"twice"});
    expect_refused(plan_text(dorsiflexion() + ", " + dorsiflexion(R"("hold_s": 1, "hold_s": 2)")),
                   "exercises[1].hold_s", {"twice"});
    expect_refused(plan_text(R"({"movement": "keyframes", "keyframes": [{"time_s": 0},
                                  {"theta_deg": 5, "time_s": 2, "theta_deg": 6}]})"),
                   "exercises[0].keyframes[1].theta_deg", {"twice"});
}

TEST(PlanLimits, DeepNestingIsRefusedBeforeAnythingRecurses) {
    for (const char open : {'[', '{'}) {
        const char close = open == '[' ? ']' : '}';
        expect_refused(nested(open, close, 100000), "", {"nested deeper than 64 levels"});
        // Inside a field whose error message used to print the value it did not like.
        expect_refused(plan_text(R"({"movement": "circumduction", "eversion_deg": [0, 5], "speed_deg_s": 5,
                                      "dorsiflexion_deg": )" +
                                 nested(open, close, 100000) + "}"),
                       "", {"nested deeper than 64 levels"});
    }
    // 64 levels are fine for the reader (the plan then says what is wrong with the value).
    expect_refused(plan_text(R"({"movement": "circumduction", "eversion_deg": [0, 5], "speed_deg_s": 5,
                                  "dorsiflexion_deg": )" +
                             nested('[', ']', 60) + "}"),
                   "exercises[0].dorsiflexion_deg", {"[from, to]"});
}

TEST(PlanLimits, ADeepFileIsRefusedNamingTheFile) {
    const auto file = testing::temp_path("deep.json");
    std::ofstream(file) << nested('[', ']', 100000);
    try {
        load_plan(file);
        ADD_FAILURE() << "a 100000-deep file was accepted";
    } catch (const PlanError& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find(file.string()), std::string::npos) << what;
        EXPECT_NE(what.find("nested deeper than 64 levels"), std::string::npos) << what;
    }
}

TEST(PlanLimits, MalformedTextIsWordedWithoutLibraryText) {
    expect_refused("{\"format\": ", "", {"not valid JSON", "line 1"});
    expect_refused("{\"format\": \"talus-plan\",\n \"version\": 1, \"name\": tru}", "", {"line 2", "true"});
    expect_refused(plan_text(dorsiflexion(), R"("rate_hz": 1e400)"), "", {"too large"});
    expect_refused(plan_text(dorsiflexion(), "\"notes\": \"caf\xe9\""), "", {"UTF-8", "byte"});
    expect_refused(plan_text(dorsiflexion(), "\"notes\": \"\xed\xa0\x80\""), "", {"UTF-8"});  // a surrogate
    expect_refused(std::string("{\"a\": 1}\0garbage", 16), "", {"not valid JSON"});
    expect_refused("", "", {"not valid JSON"});
    // Text of the file quoted in a message is cut short and shows its control characters.
    expect_refused(
        plan_text(R"({"movement": "dorsi\nflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5})"),
        "exercises[0].movement", {"'dorsi\\x0aflexion'"});
    expect_refused(plan_text(dorsiflexion(), "\"" + std::string(5000, 'k') + "\": 1"),
                   std::string(60, 'k') + "...", {"unknown field"});
}

}  // namespace
}  // namespace talus::sessions
