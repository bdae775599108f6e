// A session at a glance: how far the plan meant to go in each direction (from its exercises' end points,
// whatever the movement), how far the run went (none for a direction it never went into), the pain-free
// limit in force when it started (not a later one), and the pain presses that reached the stop rule.
#include "talus/sessions/run_summary.hpp"

#include <gtest/gtest.h>

#include "talus/kinematics/pose.hpp"

namespace talus::sessions {
namespace {

using kinematics::kPhi;
using kinematics::kPsi;
using kinematics::kTheta;

SessionPlan plan_of(std::vector<Exercise> exercises) {
    SessionPlan plan;
    plan.name = "summary";
    plan.exercises = std::move(exercises);
    return plan;
}

const DirectionSummary& direction(const RunSummary& summary, int axis, int sign) {
    for (const DirectionSummary& each : summary.directions) {
        if (each.axis == axis && each.sign == sign) {
            return each;
        }
    }
    throw std::logic_error("no such direction");
}

RomAssessment assessment_at(const std::string& when, double dorsiflexion_max_deg) {
    RomAssessment assessment;
    assessment.assessed_at = when;
    assessment.pain_free.dorsiflexion = {-20.0, dorsiflexion_max_deg};
    assessment.pain_free.eversion = {-10.0, 15.0};
    assessment.pain_free.abduction = {-8.0, 8.0};
    return assessment;
}

TEST(PlannedExtent, ComesFromTheEndPointsOfEveryKindOfMovement) {
    const SessionPlan plan = plan_of({
        Exercise{.movement = Movement::kDorsiflexion, .from_deg = -10.0, .to_deg = 15.0},
        Exercise{.movement = Movement::kCircumduction,
                 .dorsiflexion_range = {-5.0, 20.0},
                 .eversion_range = {-7.0, 4.0}},
        Exercise{.movement = Movement::kKeyframes,
                 .keyframes = {{0.0, 0.0, 0.0, 0.0}, {6.0, 2.0, 0.0, 1.0}, {0.0, 0.0, 0.0, 2.0}}},
    });
    EXPECT_DOUBLE_EQ(*planned_extent_deg(plan, kTheta, 1), 20.0);   // the circumduction's
    EXPECT_DOUBLE_EQ(*planned_extent_deg(plan, kTheta, -1), 10.0);  // the first exercise's
    EXPECT_DOUBLE_EQ(*planned_extent_deg(plan, kPhi, 1), 4.0);
    EXPECT_DOUBLE_EQ(*planned_extent_deg(plan, kPhi, -1), 7.0);
    EXPECT_DOUBLE_EQ(*planned_extent_deg(plan, kPsi, 1), 6.0);  // a keyframe's
    EXPECT_FALSE(planned_extent_deg(plan, kPsi, -1));           // never towards adduction
}

TEST(RunSummary, SaysWhatWasPlannedReachedAndAllowedForEachDirection) {
    const SessionPlan plan =
        plan_of({Exercise{.movement = Movement::kDorsiflexion, .from_deg = -10.0, .to_deg = 15.0}});
    PatientProgress progress;
    progress.assessments = {assessment_at("2026-12-01T09:00:00Z", 12.0),
                            assessment_at("2026-12-10T09:00:00Z", 18.0)};
    AchievedRange reached;
    reached.run_id = 7;
    reached.started_at = "2026-12-05T10:00:00Z";
    reached.range.dorsiflexion = {-9.5, 11.0};
    reached.range.eversion = {-0.2, 0.3};  // wobble, not an exercise
    reached.measured = true;
    progress.runs = {reached};
    progress.pain = {RunPain{7, {2, 3}, {}}};

    const RunSummary summary = summarize_run(plan, 7, reached.started_at, progress);
    EXPECT_TRUE(summary.reached_from_measured);
    ASSERT_TRUE(summary.assessment_in_force);
    EXPECT_EQ(summary.assessment_in_force->assessed_at, "2026-12-01T09:00:00Z");  // not the later one
    const DirectionSummary& dorsiflexion = direction(summary, kTheta, 1);
    EXPECT_DOUBLE_EQ(*dorsiflexion.planned_deg, 15.0);
    EXPECT_DOUBLE_EQ(*dorsiflexion.reached_deg, 11.0);
    EXPECT_DOUBLE_EQ(*dorsiflexion.pain_free_deg, 12.0);
    const DirectionSummary& plantarflexion = direction(summary, kTheta, -1);
    EXPECT_DOUBLE_EQ(*plantarflexion.planned_deg, 10.0);
    EXPECT_DOUBLE_EQ(*plantarflexion.reached_deg, 9.5);
    EXPECT_DOUBLE_EQ(*plantarflexion.pain_free_deg, 20.0);
    EXPECT_FALSE(direction(summary, kPhi, 1).planned_deg);
    EXPECT_FALSE(direction(summary, kPhi, 1).reached_deg);
    EXPECT_FALSE(direction(summary, kPhi, -1).reached_deg);
    EXPECT_DOUBLE_EQ(*direction(summary, kPhi, -1).pain_free_deg, 10.0);
    EXPECT_EQ(summary.pain.ratings.before, 2);
    EXPECT_EQ(summary.pain.ratings.after, 3);
}

TEST(RunSummary, CountsThePainPressesThatReachedTheStopRule) {
    PatientProgress progress;
    AchievedRange reached;
    reached.run_id = 3;
    progress.runs = {reached};
    PainEvent unrated;
    PainEvent mild;
    mild.rating = 4;
    PainEvent stopping;
    stopping.rating = 7;
    progress.pain = {RunPain{3, {}, {unrated, mild, stopping}}};
    progress.pain_stop_rule = 6;
    const RunSummary summary = summarize_run(plan_of({}), 3, "2026-12-05T10:00:00Z", progress);
    EXPECT_EQ(summary.pain.events.size(), 3u);
    EXPECT_EQ(summary.pain_stops, 1);
    progress.pain_stop_rule.reset();
    EXPECT_EQ(summarize_run(plan_of({}), 3, "2026-12-05T10:00:00Z", progress).pain_stops, 0);
}

TEST(RunSummary, ARunProgressDoesNotListHasNoReachedAnglesNorPain) {
    PatientProgress progress;
    progress.assessments = {assessment_at("2026-12-01T09:00:00Z", 12.0)};
    const RunSummary summary =
        summarize_run(plan_of({Exercise{.movement = Movement::kEversion, .from_deg = -5.0, .to_deg = 10.0}}),
                      99, "2026-12-05T10:00:00Z", progress);
    for (const DirectionSummary& each : summary.directions) {
        EXPECT_FALSE(each.reached_deg);
    }
    EXPECT_DOUBLE_EQ(*direction(summary, kPhi, 1).planned_deg, 10.0);
    EXPECT_FALSE(summary.reached_from_measured);
    EXPECT_TRUE(summary.pain.events.empty());
    EXPECT_FALSE(summary.pain.ratings.before);
}

}  // namespace
}  // namespace talus::sessions
