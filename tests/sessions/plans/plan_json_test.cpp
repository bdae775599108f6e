// Plan files: what parses, what round-trips, and every way a file can be wrong naming its field.
#include "talus/sessions/plan_json.hpp"

#include <cmath>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "support/plans.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/plan_limits.hpp"

namespace talus::sessions {
namespace {

const std::string kMinimal =
    R"({"format": "talus-plan", "version": 1, "name": "p", "exercises": [
         {"movement": "dorsiflexion", "from_deg": -15, "to_deg": 20, "speed_deg_s": 10}]})";

std::string with_exercise(const std::string& exercise) {
    return R"({"format": "talus-plan", "version": 1, "name": "p", "exercises": [)" + exercise + "]}";
}

/// Parsing fails with a PlanError whose path is expected_path and whose message mentions `mentions`.
void expect_error(const std::string& text, const std::string& expected_path,
                  const std::string& mentions = "") {
    try {
        parse_plan(text);
        ADD_FAILURE() << "parsed without error: " << text;
    } catch (const PlanError& error) {
        EXPECT_EQ(error.path(), expected_path) << error.what();
        EXPECT_NE(std::string(error.what()).find(mentions), std::string::npos) << error.what();
        if (!expected_path.empty()) {
            EXPECT_EQ(std::string(error.what()).rfind(expected_path + ": ", 0), 0u) << error.what();
        }
    }
}

TEST(PlanJson, MinimalPlanTakesTheDefaults) {
    const SessionPlan plan = parse_plan(kMinimal);
    EXPECT_EQ(plan.name, "p");
    EXPECT_FALSE(plan.patient_code);
    EXPECT_DOUBLE_EQ(plan.rate_hz, 100.0);
    ASSERT_EQ(plan.exercises.size(), 1u);
    const Exercise& exercise = plan.exercises[0];
    EXPECT_EQ(exercise.movement, Movement::kDorsiflexion);
    EXPECT_EQ(exercise.profile, MotionProfile::kMinimumJerk);
    EXPECT_EQ(exercise.repetitions, 1);
    EXPECT_DOUBLE_EQ(exercise.from_deg, -15.0);
    EXPECT_DOUBLE_EQ(exercise.to_deg, 20.0);
}

TEST(PlanJson, EveryMovementAndProfileRoundTrips) {
    const std::string text = R"({"format": "talus-plan", "version": 1, "name": "all", "patient": "P-7",
      "rate_hz": 250, "transition_speed_deg_s": 7.5, "warm_up": {"repetitions": 2, "range_fraction": 0.4},
      "source": "a guideline", "notes": "n",
      "exercises": [
        {"movement": "eversion", "from_deg": -5, "to_deg": 12, "speed_deg_s": 8, "repetitions": 3,
         "hold_s": 1.5, "rest_s": 4, "profile": "cosine", "notes": "x"},
        {"movement": "abduction", "from_deg": -4, "to_deg": 4, "speed_deg_s": 6, "profile": "trapezoid",
         "accel_deg_s2": 20},
        {"movement": "circumduction", "dorsiflexion_deg": [-10, 12], "eversion_deg": [-4, 9], "speed_deg_s": 9},
        {"movement": "keyframes", "keyframes": [{"psi_deg": 0, "theta_deg": 0, "phi_deg": 0, "time_s": 0},
                                                {"psi_deg": 2, "theta_deg": 10, "phi_deg": -3, "time_s": 4}]}]})";
    const SessionPlan plan = parse_plan(text);
    const SessionPlan again = parse_plan(plan_to_json(plan));
    EXPECT_EQ(plan_to_json(again), plan_to_json(plan));
    EXPECT_EQ(again.patient_code.value_or(""), "P-7");
    EXPECT_DOUBLE_EQ(again.rate_hz, 250.0);
    ASSERT_TRUE(again.warm_up);
    EXPECT_DOUBLE_EQ(again.warm_up->range_fraction, 0.4);
    ASSERT_EQ(again.exercises.size(), 4u);
    EXPECT_EQ(again.exercises[0].profile, MotionProfile::kCosine);
    EXPECT_DOUBLE_EQ(*again.exercises[1].accel_deg_s2, 20.0);
    EXPECT_DOUBLE_EQ(again.exercises[2].eversion_range.to_deg, 9.0);
    EXPECT_DOUBLE_EQ(again.exercises[3].keyframes[1].theta_deg, 10.0);
}

TEST(PlanJson, DocumentErrors) {
    expect_error("{not json", "", "not valid JSON");
    expect_error("[1, 2]", "", "expected an object");
    expect_error(R"({"version": 1, "name": "p", "exercises": []})", "format", "missing");
    expect_error(R"({"format": "talus-profile", "version": 1})", "format", "talus-plan");
    expect_error(R"({"format": "talus-plan", "version": 2, "name": "p", "exercises": []})", "version",
                 "version 1");
    expect_error(R"({"format": "talus-plan", "version": "1"})", "version", "whole number");
    expect_error(R"({"format": "talus-plan", "version": 1, "exercises": []})", "name", "missing");
    expect_error(R"({"format": "talus-plan", "version": 1, "name": "", "exercises": [{}]})",
                 "exercises[0].movement", "missing");
    expect_error(R"({"format": "talus-plan", "version": 1, "name": "p"})", "exercises", "missing");
    expect_error(R"({"format": "talus-plan", "version": 1, "name": "p", "exercises": {}})", "exercises",
                 "expected an array");
    expect_error(R"({"format": "talus-plan", "version": 1, "name": "p", "exercises": []})", "exercises",
                 "at least one");
    expect_error(R"({"format": "talus-plan", "version": 1, "name": "p", "rate_hzz": 100, "exercises": []})",
                 "rate_hzz", "unknown field");
}

TEST(PlanJson, PlanLevelValueErrors) {
    const std::string exercise =
        R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5})";
    auto plan_with = [&](const std::string& fields) {
        return R"({"format": "talus-plan", "version": 1, "name": "p", )" + fields + R"(, "exercises": [)" +
               exercise + "]}";
    };
    expect_error(plan_with(R"("rate_hz": 0)"), "rate_hz", "50..500");
    expect_error(plan_with(R"("rate_hz": "fast")"), "rate_hz", "expected a number");
    expect_error(plan_with(R"("transition_speed_deg_s": -1)"), "transition_speed_deg_s", "positive");
    expect_error(plan_with(R"("patient": 12)"), "patient", "expected a string");
    expect_error(plan_with(R"("patient": "")"), "patient", "must not be empty");
    expect_error(plan_with(R"("warm_up": {"repetitions": 0})"), "warm_up.repetitions", "1..");
    expect_error(plan_with(R"("warm_up": {"range_fraction": 1.5})"), "warm_up.range_fraction", "[0.05, 1]");
    expect_error(plan_with(R"("warm_up": {"fraction": 0.5})"), "warm_up.fraction", "unknown field");
    expect_error(plan_with(R"("warm_up": 3)"), "warm_up", "expected an object");
    expect_error(R"({"format": "talus-plan", "version": 1, "name": "", "exercises": [)" + exercise + "]}",
                 "name", "empty");
}

TEST(PlanJson, ExerciseErrorsNameTheirPath) {
    const std::string good = R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5})";
    auto second = [&](const std::string& bad) { return with_exercise(good + ", " + bad); };
    expect_error(second(R"({"movement": "plantarflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5})"),
                 "exercises[1].movement", "unknown movement 'plantarflexion'");
    expect_error(second(R"({"movement": "dorsiflexion", "to_deg": 5, "speed_deg_s": 5})"),
                 "exercises[1].from_deg", "missing");
    expect_error(second(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5})"),
                 "exercises[1].speed_deg_s", "missing");
    expect_error(second(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 0})"),
                 "exercises[1].speed_deg_s", "positive");
    expect_error(second(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": -2})"),
                 "exercises[1].speed_deg_s", "positive");
    expect_error(second(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 0, "speed_deg_s": 5})"),
                 "exercises[1].to_deg", "equals from_deg");
    expect_error(second(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 120, "speed_deg_s": 5})"),
                 "exercises[1].to_deg", "beyond");
    expect_error(second(R"({"movement": "dorsiflexion", "from_deg": "0", "to_deg": 5, "speed_deg_s": 5})"),
                 "exercises[1].from_deg", "expected a number");
    expect_error(
        second(
            R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5, "repetitions": 2.5})"),
        "exercises[1].repetitions", "whole number");
    expect_error(
        second(
            R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5, "repetitions": 0})"),
        "exercises[1].repetitions", "1..");
    expect_error(
        second(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5, "hold_s": -1})"),
        "exercises[1].hold_s", "zero or more");
    expect_error(
        second(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5, "rest_s": -1})"),
        "exercises[1].rest_s", "zero or more");
    expect_error(
        second(
            R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5, "profile": "linear"})"),
        "exercises[1].profile", "unknown profile 'linear'");
    expect_error(
        second(
            R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5, "profile": "trapezoid"})"),
        "exercises[1].accel_deg_s2", "missing");
    expect_error(second(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5,
                            "profile": "trapezoid", "accel_deg_s2": 0})"),
                 "exercises[1].accel_deg_s2", "positive");
    expect_error(
        second(
            R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5, "accel_deg_s2": 10})"),
        "exercises[1].accel_deg_s2", "only a trapezoid");
    expect_error(
        second(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5, "speed": 3})"),
        "exercises[1].speed", "unknown field");
    expect_error(second(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 5, "speed_deg_s": 5,
                            "eversion_deg": [0, 1]})"),
                 "exercises[1].eversion_deg", "not used by a dorsiflexion");
    expect_error(second("7"), "exercises[1]", "expected an object");
}

TEST(PlanJson, CircumductionAndKeyframeErrors) {
    expect_error(
        with_exercise(R"({"movement": "circumduction", "dorsiflexion_deg": [-5, 5], "speed_deg_s": 5})"),
        "exercises[0].eversion_deg", "missing");
    expect_error(
        with_exercise(R"({"movement": "circumduction", "dorsiflexion_deg": [-5], "eversion_deg": [0, 5],
                                   "speed_deg_s": 5})"),
        "exercises[0].dorsiflexion_deg", "[from, to]");
    expect_error(
        with_exercise(R"({"movement": "circumduction", "dorsiflexion_deg": [3, 3], "eversion_deg": [0, 5],
                                   "speed_deg_s": 5})"),
        "exercises[0].dorsiflexion_deg", "empty");
    expect_error(with_exercise(R"({"movement": "circumduction", "from_deg": 1, "dorsiflexion_deg": [0, 3],
                                   "eversion_deg": [0, 5], "speed_deg_s": 5})"),
                 "exercises[0].from_deg", "not used by a circumduction");
    expect_error(with_exercise(R"({"movement": "keyframes"})"), "exercises[0].keyframes", "missing");
    expect_error(with_exercise(R"({"movement": "keyframes", "keyframes": [{"time_s": 0}]})"),
                 "exercises[0].keyframes", "at least two");
    expect_error(with_exercise(R"({"movement": "keyframes", "keyframes": [{"time_s": 1}, {"time_s": 2}]})"),
                 "exercises[0].keyframes[0].time_s", "must be at 0");
    expect_error(with_exercise(R"({"movement": "keyframes", "keyframes": [{"time_s": 0}, {"time_s": 2},
                                                                         {"time_s": 2}]})"),
                 "exercises[0].keyframes[2].time_s", "later than");
    expect_error(
        with_exercise(R"({"movement": "keyframes", "keyframes": [{"time_s": 0}, {"theta_deg": 5}]})"),
        "exercises[0].keyframes[1].time_s", "missing");
    expect_error(
        with_exercise(R"({"movement": "keyframes", "keyframes": [{"time_s": 0}, {"time_s": 3, "tilt": 5}]})"),
        "exercises[0].keyframes[1].tilt", "unknown field");
    expect_error(with_exercise(R"({"movement": "keyframes", "keyframes": [{"time_s": 0}, {"time_s": 3}],
                                   "speed_deg_s": 4})"),
                 "exercises[0].speed_deg_s", "not used by a keyframes");
}

TEST(PlanJson, HandBuiltPlansAreCheckedToo) {
    SessionPlan plan = testing::single_exercise_plan(Movement::kEversion, 0, 5, 5);
    EXPECT_NO_THROW(check_plan(plan));
    plan.exercises[0].speed_deg_s = std::nan("");
    try {
        check_plan(plan);
        ADD_FAILURE() << "NaN speed accepted";
    } catch (const PlanError& error) {
        EXPECT_EQ(error.path(), "exercises[0].speed_deg_s");
    }
    plan.exercises[0].speed_deg_s = 5;
    plan.exercises[0].to_deg = std::numeric_limits<double>::infinity();
    EXPECT_THROW(check_plan(plan), PlanError);
}

/// What check_plan says of a hand-built plan: "path: reason", or "" when it passes.
std::string refusal_of(const SessionPlan& plan) {
    try {
        check_plan(plan);
        return "";
    } catch (const PlanError& error) {
        return error.path() + ": " + error.reason();
    }
}

TEST(PlanJson, TextIsOneBoundedLineOrNotesWithoutControlCharactersOrBidiControls) {
    const SessionPlan good = testing::single_exercise_plan(Movement::kEversion, 0, 5, 5);
    auto named = [&](const std::string& name) {
        SessionPlan plan = good;
        plan.name = name;
        return plan;
    };
    EXPECT_EQ(refusal_of(named(
                  "Dorsiflexi\xc3\xb3n, semana 2 \xe8\xb6\xb3\xe9\xa6\x96 \xd7\xa9\xd7\x9c\xd7\x95\xd7\x9d")),
              "");
    EXPECT_EQ(refusal_of(named("\x1b[2J\x1b]0;owned\x07")),
              "name: has a control character (U+001B) at character 1");
    EXPECT_EQ(refusal_of(named("week\t2")), "name: has a control character (U+0009) at character 5");
    EXPECT_EQ(refusal_of(named("a\nb")), "name: has a control character (U+000A) at character 2");
    EXPECT_EQ(refusal_of(named("del\x7f")), "name: has a control character (U+007F) at character 4");
    EXPECT_EQ(refusal_of(named("c1\xc2\x9b"
                               "2J")),
              "name: has a control character (U+009B) at character 3");
    EXPECT_EQ(refusal_of(named("x\xe2\x80\xa8y")),
              "name: has a line break (U+2028) at character 2 (it is one line)");
    EXPECT_EQ(refusal_of(named("gpj.\xe2\x80\xae" "exe")),
              "name: has a bidirectional control (U+202E) at character 5, which reorders what is shown");
    EXPECT_EQ(refusal_of(named("\xe2\x81\xa6x")),
              "name: has a bidirectional control (U+2066) at character 1, which reorders what is shown");
    EXPECT_EQ(refusal_of(named("bad \xff")), "name: is not valid UTF-8 (byte 0xFF at offset 4)");
    EXPECT_EQ(refusal_of(named(std::string(kMaxPlanNameCharacters, 'n'))), "");
    EXPECT_EQ(refusal_of(named(std::string(10 * 1024 * 1024, 'n'))),
              "name: is 10485760 characters long; at most 200");

    SessionPlan plan = good;
    plan.notes = "line one\n\tline two\r\n";  // notes and the source keep their lines and tabs
    plan.source = "Author (2024),\npage 3";
    plan.exercises[0].notes = "slowly\nthen hold";
    EXPECT_EQ(refusal_of(plan), "");
    plan.exercises[0].notes = "\x1b[31mred";
    EXPECT_EQ(refusal_of(plan), "exercises[0].notes: has a control character (U+001B) at character 1");
    plan.exercises[0].notes = std::string(kMaxPlanNotesCharacters + 1, 'x');
    EXPECT_EQ(refusal_of(plan), "exercises[0].notes: is 10001 characters long; at most 10000");
    plan.exercises[0].notes.clear();
    plan.notes = "\x1b";
    EXPECT_EQ(refusal_of(plan), "notes: has a control character (U+001B) at character 1");
    plan.notes.clear();
    plan.source = "\xe2\x80\xad";
    EXPECT_EQ(refusal_of(plan).rfind("source: has a bidirectional control (U+202D)", 0), 0u)
        << refusal_of(plan);
    plan.source.clear();
    plan.patient_code = "P\x01";
    EXPECT_EQ(refusal_of(plan), "patient: has a control character (U+0001) at character 2");
    plan.patient_code = std::string(33, 'P');
    EXPECT_EQ(refusal_of(plan), "patient: is 33 characters long; at most 32");

    // From a file the same, named by its path; a plan recorded before the rules is read as it was.
    const std::string escaped =
        R"({"format": "talus-plan", "version": 1, "name": "\u001b[2Jx", "exercises": [
         {"movement": "dorsiflexion", "from_deg": -15, "to_deg": 20, "speed_deg_s": 10}]})";
    expect_error(escaped, "name", "control character (U+001B)");
    EXPECT_EQ(parse_plan(escaped, PlanText::kAsRecorded).name, "\x1b[2Jx");
}

TEST(PlanJson, LoadPlanNamesAMissingFile) {
    try {
        load_plan("/nonexistent/plan.json");
        ADD_FAILURE();
    } catch (const PlanError& error) {
        EXPECT_NE(std::string(error.what()).find("/nonexistent/plan.json"), std::string::npos);
    }
    const auto file = testing::temp_path("plan.json");
    std::ofstream(file) << kMinimal;
    EXPECT_EQ(load_plan(file).name, "p");
}

}  // namespace
}  // namespace talus::sessions
