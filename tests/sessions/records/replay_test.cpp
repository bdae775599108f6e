// Replay reads back exactly what was written, with measured poses beside the commanded ones.
#include "talus/sessions/replay.hpp"

#include <sstream>

#include <gtest/gtest.h>

#include "support/file_modes.hpp"
#include "support/profiles.hpp"
#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/sample_writer.hpp"

namespace talus::sessions {
namespace {

class ReplayOnBothBackends : public testing::StoreBackendTest {};

TEST_P(ReplayOnBothBackends, EqualsWhatTheWriterWrote) {
    const auto file = fresh_location("replay.sqlite");
    auto fixture = testing::store_with_run(file);
    const auto written = testing::logged_samples(800);
    {
        SampleWriter writer(file, fixture.run.id);
        for (const LoggedSample& sample : written) {
            writer.push(sample);
        }
        writer.push(RunEvent{3.0, EventKind::kStop, "clinician stopped"});
    }
    fixture.store.finish_run(fixture.run.id, RunOutcome::kStopped);
    const RunReplay replay = RunReplay::load(fixture.store, fixture.run.id);
    EXPECT_EQ(replay.run().outcome, RunOutcome::kStopped);
    EXPECT_EQ(replay.plan().name, "test");
    EXPECT_EQ(replay.profile().name, testing::well_conditioned_profile().name);  // the frozen copy
    ASSERT_EQ(replay.samples().size(), written.size());
    const std::vector<TrajectorySample> stream = replay.commanded_stream();
    for (std::size_t i = 0; i < written.size(); ++i) {
        EXPECT_EQ(stream[i].t_s, written[i].commanded.t_s);
        EXPECT_EQ(stream[i].angles_rad, written[i].commanded.angles_rad);
        EXPECT_EQ(stream[i].lengths_m, written[i].commanded.lengths_m);
        EXPECT_EQ(stream[i].exercise_index, written[i].commanded.exercise_index);
        const ReplaySample& sample = replay.samples()[i];
        ASSERT_EQ(sample.measured_lengths_m.has_value(), written[i].measured_lengths_m.has_value());
        if (sample.measured_lengths_m) {
            // Forward kinematics on the frozen profile: 0.1 mm longer legs are a pose within a degree.
            ASSERT_TRUE(sample.measured_angles_rad);
            EXPECT_LT((*sample.measured_angles_rad - sample.commanded.angles_rad).norm(), 0.02);
        }
    }
    ASSERT_EQ(replay.events().size(), 1u);
    EXPECT_EQ(replay.events()[0].event.kind, EventKind::kStop);
}

TEST_P(ReplayOnBothBackends, ScrubsToTheSampleAtATime) {
    auto fixture = testing::store_with_run(fresh_location("scrub.sqlite"));
    fixture.store.append(fixture.run.id, testing::logged_samples(300));
    const RunReplay replay = RunReplay::load(fixture.store, fixture.run.id);
    EXPECT_EQ(replay.index_at(-1.0), 0u);
    EXPECT_EQ(replay.index_at(1.005), 100u);
    EXPECT_EQ(replay.index_at(1.01), 101u);
    EXPECT_EQ(replay.index_at(1e9), 299u);
    EXPECT_NEAR(replay.duration_s(), 2.99, 1e-9);
}

TEST(Replay, ExportsCsvWithEmptyCellsForMissingMeasurements) {
    auto fixture = testing::store_with_run(testing::temp_path("csv.sqlite"));
    fixture.store.append(fixture.run.id, testing::logged_samples(3));
    const RunReplay replay = RunReplay::load(fixture.store, fixture.run.id);
    std::istringstream csv(replay_to_csv(replay));
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("sequence,t_s,exercise,repetition,phase,psi_deg", 0), 0u);
    std::string first;
    std::getline(csv, first);
    EXPECT_EQ(first.substr(first.size() - 9), ",,,,,,,,,");  // sample 0 was not measured
    std::string second;
    std::getline(csv, second);
    EXPECT_EQ(second.substr(second.size() - 9), ",moving,0") << second;
    const auto file = testing::temp_path("run.csv");
    export_replay_csv(replay, file);
    EXPECT_GT(std::filesystem::file_size(file), header.size());
    EXPECT_THROW(export_replay_csv(replay, "/nonexistent-dir/run.csv"), StoreError);
}

TEST(Replay, ACsvExportIsOwnerOnlyWhateverTheUmaskEvenOverAFileReadableByAll) {
    const testing::UmaskGuard umask(022);
    auto fixture = testing::store_with_run(testing::temp_path("csv-mode.sqlite"));
    fixture.store.append(fixture.run.id, testing::logged_samples(3));
    const RunReplay replay = RunReplay::load(fixture.store, fixture.run.id);
    const auto file = testing::temp_path("run-mode.csv");
    export_replay_csv(replay, file);
    EXPECT_EQ(testing::mode_of(file), 0600u);
    std::filesystem::permissions(file, std::filesystem::perms(0644));
    export_replay_csv(replay, file);  // a file chosen again, made readable by all meanwhile
    EXPECT_EQ(testing::mode_of(file), 0600u);
    EXPECT_EQ(std::filesystem::file_size(file), replay_to_csv(replay).size());
    EXPECT_FALSE(std::filesystem::exists(file.string() + ".writing"));
}

TEST_P(ReplayOnBothBackends, UnknownRunIsAStoreError) {
    auto fixture = testing::store_with_run(fresh_location("unknown.sqlite"));
    EXPECT_THROW(RunReplay::load(fixture.store, 12345), StoreError);
}

TALUS_ON_BOTH_BACKENDS(ReplayOnBothBackends);

}  // namespace
}  // namespace talus::sessions
