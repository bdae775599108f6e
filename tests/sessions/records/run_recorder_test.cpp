// A run's life in the store: opened, logged, closed with its outcome; what is kept when it is not closed;
// and a log problem that is reported rather than hidden.
#include "talus/sessions/run_recorder.hpp"

#include <gtest/gtest.h>

#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/run_log_space.hpp"
#include "talus/sessions/run_recovery.hpp"
#include "talus/sessions/session_store.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::sessions {
namespace {

/// A second run for the fixture's patient, with the same frozen plan and profile.
NewRun another_run(const testing::StoreWithRun& fixture) {
    return {fixture.patient.id, std::nullopt, fixture.run.plan_json, fixture.run.profile_json, "sim"};
}

class RunRecorderOnBothBackends : public testing::StoreBackendTest {};

TEST_P(RunRecorderOnBothBackends, FinishClosesTheRunWithItsOutcomeAfterEverySampleIsCommitted) {
    const auto file = fresh_location("recorder.sqlite");
    auto fixture = testing::store_with_run(file);
    RunRecorder recorder(fixture.store, another_run(fixture), {std::chrono::milliseconds(5000)});
    EXPECT_NE(recorder.run().id, fixture.run.id);
    for (const LoggedSample& sample : testing::logged_samples(120)) {
        recorder.writer().push(sample);
    }
    recorder.writer().push(RunEvent{0.4, EventKind::kEmergencyStop, "pressed"});
    // The flush interval is far longer than the test: only finish() can have committed them.
    const RecordedRun recorded = recorder.finish(RunOutcome::kEmergencyStop);
    EXPECT_EQ(recorded.run_id, recorder.run().id);
    EXPECT_EQ(recorded.samples_kept, 120);
    EXPECT_FALSE(recorded.log_problem);
    const std::optional<RunRecord> stored = fixture.store.run(recorder.run().id);
    ASSERT_TRUE(stored);
    EXPECT_EQ(stored->outcome, RunOutcome::kEmergencyStop);
    EXPECT_TRUE(stored->ended_at);
    EXPECT_EQ(fixture.store.events(recorder.run().id).size(), 1u);
    EXPECT_TRUE(recorder.finished());
}

TEST_P(RunRecorderOnBothBackends, ASecondFinishChangesNothing) {
    const auto file = fresh_location("recorder-twice.sqlite");
    auto fixture = testing::store_with_run(file);
    RunRecorder recorder(fixture.store, another_run(fixture));
    recorder.writer().push(testing::logged_samples(1)[0]);
    const RecordedRun first = recorder.finish(RunOutcome::kCompleted);
    const RecordedRun second = recorder.finish(RunOutcome::kDeviceFault);
    EXPECT_EQ(second.outcome, RunOutcome::kCompleted);
    EXPECT_EQ(second.samples_kept, first.samples_kept);
    EXPECT_EQ(fixture.store.run(recorder.run().id)->outcome, RunOutcome::kCompleted);
}

TEST_P(RunRecorderOnBothBackends, DestroyedWithoutFinishKeepsTheSamplesAndLeavesTheRunInterrupted) {
    const auto file = fresh_location("recorder-abandoned.sqlite");
    auto fixture = testing::store_with_run(file);
    std::int64_t run_id = 0;
    {
        RunRecorder recorder(fixture.store, another_run(fixture), {std::chrono::milliseconds(5000)});
        run_id = recorder.run().id;
        for (const LoggedSample& sample : testing::logged_samples(40)) {
            recorder.writer().push(sample);
        }
    }
    EXPECT_EQ(fixture.store.sample_count(run_id), 40);
    const std::optional<RunRecord> stored = fixture.store.run(run_id);
    ASSERT_TRUE(stored);
    EXPECT_FALSE(stored->outcome) << "a run nobody closed must not claim an outcome";
}

TEST_P(RunRecorderOnBothBackends, ARefusedRowIsALogProblemAndTheRestIsKept) {
    const auto file = fresh_location("recorder-refused.sqlite");
    auto fixture = testing::store_with_run(file);
    RunRecorder recorder(fixture.store, another_run(fixture), {std::chrono::milliseconds(5000)});
    const auto samples = testing::logged_samples(3);
    recorder.writer().push(samples[0]);
    recorder.writer().push(samples[1]);
    recorder.writer().push(samples[1]);  // the same sequence twice
    const RecordedRun recorded = recorder.finish(RunOutcome::kStopped);
    ASSERT_TRUE(recorded.log_problem);
    EXPECT_TRUE(recorded.log_problem->find("UNIQUE") != std::string::npos ||
                recorded.log_problem->find("unique") != std::string::npos)
        << *recorded.log_problem;
    EXPECT_EQ(recorded.samples_kept, 2);
    EXPECT_EQ(fixture.store.run(recorder.run().id)->outcome, RunOutcome::kStopped);
}

TEST(RunRecorder, AFullDatabaseMidRunSavesTheRestAndNamesTheFileInTheResult) {
    const auto file = testing::temp_path("recorder-full.sqlite");
    auto fixture = testing::store_with_run(file);
    SampleWriterOptions options;
    // A limit below the size the run's own row may bring the file to holds it at that size (SQLite's rule).
    options.max_page_count = testing::fill_to_the_last_page(file).page_count;
    RunRecorder recorder(fixture.store, another_run(fixture), options);
    for (const LoggedSample& sample : testing::logged_samples(475)) {
        recorder.writer().push(sample);
    }
    const RecordedRun recorded = recorder.finish(RunOutcome::kStopped);
    EXPECT_EQ(recorded.samples_kept, 0);
    EXPECT_EQ(recorded.samples_recovered, 475);
    ASSERT_EQ(recorded.recovery_files.size(), 1u);
    ASSERT_TRUE(recorded.log_problem);
    const std::string& problem = *recorded.log_problem;
    EXPECT_NE(problem.find("full"), std::string::npos) << problem;
    EXPECT_NE(problem.find("475 samples"), std::string::npos) << problem;
    EXPECT_NE(problem.find(recorded.recovery_files[0].string()), std::string::npos) << problem;
    EXPECT_NE(problem.find("talus-cli db recover " + recorded.recovery_files[0].string() + " --db " +
                           file.string()),
              std::string::npos)
        << problem;
    EXPECT_EQ(fixture.store.run(recorded.run_id)->outcome, RunOutcome::kStopped);
    EXPECT_EQ(import_run_recovery(fixture.store, recorded.recovery_files[0]).samples, 475);
    EXPECT_EQ(fixture.store.sample_count(recorded.run_id), 475);
}

TEST(RunRecorder, TheSpaceALogNeedsIsComparedWithTheDisk) {
    const auto file = testing::temp_path("space.sqlite");
    auto fixture = testing::store_with_run(file);
    const SessionPlan plan = parse_plan(fixture.run.plan_json);
    const std::int64_t samples = samples_to_log(plan);
    EXPECT_GE(samples, static_cast<std::int64_t>(plan_duration_s(plan) * plan.rate_hz));
    EXPECT_EQ(log_bytes_needed(1000), static_cast<std::int64_t>(1000 * kLogBytesPerSample * kLogSpaceMargin) +
                                          kLogSpaceAllowanceBytes);
    const LogSpace space = log_space_for(file, samples);
    EXPECT_GT(space.free_bytes, 0);
    EXPECT_EQ(space.needed_bytes, log_bytes_needed(samples));
    // No disk holds an exabyte of samples.
    EXPECT_FALSE(log_space_for(file, std::int64_t{1} << 52).enough());
    EXPECT_THROW(log_space_for("/nonexistent-dir/x/talus.sqlite", 10), StoreError);
}

TEST_P(RunRecorderOnBothBackends, ARunForAPatientWhoDoesNotExistIsRefused) {
    const auto file = fresh_location("recorder-nopatient.sqlite");
    auto fixture = testing::store_with_run(file);
    NewRun run = another_run(fixture);
    run.patient_id += 99;
    EXPECT_THROW(RunRecorder(fixture.store, run), StoreError);
    EXPECT_EQ(fixture.store.runs().size(), 1u);
}

TALUS_ON_BOTH_BACKENDS(RunRecorderOnBothBackends);

}  // namespace
}  // namespace talus::sessions
