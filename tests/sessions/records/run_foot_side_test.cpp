// Each run keeps the foot its plan was mirrored for; progress reads the foot's angles back, and runs from
// before the foot was recorded keep their angles as logged.
#include <gtest/gtest.h>

#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/session_store.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::sessions {
namespace {

using kinematics::FootSide;

/// A run of an eversion to 15 degrees (and abduction to 6) for `side`, its samples as the streamer logs them:
/// the platform's angles.
RunRecord log_run(SessionStore& store, const Patient& patient, FootSide side) {
    SessionPlan plan = testing::single_exercise_plan(Movement::kEversion, -5, 15, 10);
    Exercise abduction = testing::single_exercise_plan(Movement::kAbduction, -3, 6, 10).exercises.front();
    plan.exercises.push_back(abduction);
    NewRun run{patient.id,
               std::nullopt,
               plan_to_json(plan),
               kinematics::device_profile_to_json(testing::default_profile()),
               "sim",
               side};
    const RunRecord record = store.begin_run(run);
    const Trajectory trajectory = expand_plan(plan, testing::default_mechanism(), side);
    std::vector<LoggedSample> samples;
    for (std::size_t i = 0; i < trajectory.samples.size(); ++i) {
        LoggedSample sample;
        sample.sequence = static_cast<std::int64_t>(i);
        sample.commanded = trajectory.samples[i];
        samples.push_back(sample);
    }
    store.append(record.id, samples);
    store.finish_run(record.id, RunOutcome::kCompleted);
    return *store.run(record.id);
}

class RunFootSideOnBothBackends : public testing::StoreBackendTest {};

TEST_P(RunFootSideOnBothBackends, EachRunKeepsItsFootAndProgressIsInTheFootsAngles) {
    SessionStore store(fresh_location("feet.sqlite"));
    NewPatient fields;
    fields.code = "P-1";
    const Patient patient = store.add_patient(fields);
    const RunRecord left = log_run(store, patient, FootSide::kLeft);
    const RunRecord right = log_run(store, patient, FootSide::kRight);
    EXPECT_EQ(left.side, FootSide::kLeft);
    EXPECT_EQ(right.side, FootSide::kRight);
    // On the platform the left foot's eversion is -phi: its samples say so...
    double lowest_left_phi_deg = 0.0;
    for (const LoggedSample& sample : store.samples(left.id)) {
        lowest_left_phi_deg =
            std::min(lowest_left_phi_deg, kinematics::degrees(sample.commanded.angles_rad.z()));
    }
    EXPECT_NEAR(lowest_left_phi_deg, -15.0, 1e-6);
    // ...and progress gives both runs in the foot's own angles, the same for either foot.
    const std::vector<AchievedRange> achieved = store.achieved_ranges(patient.id);
    ASSERT_EQ(achieved.size(), 2u);
    for (const AchievedRange& run : achieved) {
        EXPECT_NEAR(run.range.eversion.max_deg, 15.0, 1e-6) << run.run_id;
        EXPECT_NEAR(run.range.eversion.min_deg, -5.0, 1e-6) << run.run_id;
        EXPECT_NEAR(run.range.abduction.max_deg, 6.0, 1e-6) << run.run_id;
        EXPECT_NEAR(run.range.abduction.min_deg, -3.0, 1e-6) << run.run_id;
    }
    EXPECT_EQ(clinical_angles_of(left, kinematics::Angles(0.1, 0.2, 0.3)),
              kinematics::Angles(0.1, 0.2, -0.3));
}

TEST(RunFootSide, ARunFromBeforeFeetWereRecordedHasNoneAndKeepsItsAnglesAsLogged) {
    const auto file = testing::temp_path("v4.sqlite");
    testing::database_at_version(file, 4);
    testing::execute_sql(
        file,
        "INSERT INTO patients (code, code_key, created_at) VALUES ('OLD', 'old', '2025-01-01');"
        "INSERT INTO runs (patient_id, plan_name, plan_json, profile_json, device, started_at) "
        "VALUES (1, 'p', '{}', '{}', 'sim', '2025-01-02');");
    const SessionStore store(file);
    EXPECT_EQ(store.schema_version(), kSchemaVersion);
    const auto runs = store.runs(1);
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_FALSE(runs.front().side);
    EXPECT_EQ(clinical_angles_of(runs.front(), kinematics::Angles(0.1, 0.2, 0.3)),
              kinematics::Angles(0.1, 0.2, 0.3));
}

TALUS_ON_BOTH_BACKENDS(RunFootSideOnBothBackends);

}  // namespace
}  // namespace talus::sessions
