// The batched writer: commits on its own within the flush interval, a reader can read while it writes,
// and a process killed with SIGKILL mid-run leaves an intact file missing at most 200 ms of samples.
#include "talus/sessions/sample_writer.hpp"

#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/run_recovery.hpp"

namespace talus::sessions {
namespace {

using namespace std::chrono_literals;

class SampleWriterOnBothBackends : public testing::StoreBackendTest {};

TEST_P(SampleWriterOnBothBackends, CommitsWithinTheFlushIntervalWithoutBeingAsked) {
    const auto file = fresh_location("writer.sqlite");
    auto fixture = testing::store_with_run(file);
    SampleWriter writer(file, fixture.run.id);
    for (const LoggedSample& sample : testing::logged_samples(300)) {
        writer.push(sample);
    }
    writer.push(RunEvent{0.5, EventKind::kPause, "clinician paused"});
    const auto deadline = std::chrono::steady_clock::now() + 2s;
    while (fixture.store.sample_count(fixture.run.id) < 300 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(10ms);
    }
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 300);
    EXPECT_EQ(fixture.store.events(fixture.run.id).size(), 1u);
    EXPECT_FALSE(writer.error());
}

TEST_P(SampleWriterOnBothBackends, FlushWaitsForTheCommitAndLateFeedbackFillsItsSample) {
    const auto file = fresh_location("flush.sqlite");
    auto fixture = testing::store_with_run(file);
    SampleWriter writer(file, fixture.run.id, {std::chrono::milliseconds(1000)});
    const auto samples = testing::logged_samples(10);
    for (const LoggedSample& sample : samples) {
        writer.push(sample);
    }
    writer.push(Measurement{2, Eigen::Vector3d(0.2, 0.2, 0.2), std::nullopt, std::nullopt});
    EXPECT_TRUE(writer.flush());
    EXPECT_EQ(writer.samples_committed(), 10);
    EXPECT_EQ(*fixture.store.samples(fixture.run.id)[2].measured_lengths_m, Eigen::Vector3d(0.2, 0.2, 0.2));
    writer.close();
    writer.push(samples[0]);  // ignored after close
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 10);
}

TEST_P(SampleWriterOnBothBackends, AFailedCommitIsReportedNotHidden) {
    const auto file = fresh_location("fail.sqlite");
    auto fixture = testing::store_with_run(file);
    SampleWriter writer(file, fixture.run.id);
    const auto samples = testing::logged_samples(2);
    writer.push(samples[0]);
    writer.push(samples[0]);  // the same sequence twice: the database refuses the batch
    EXPECT_FALSE(writer.flush());
    ASSERT_TRUE(writer.error());
    // SQLite says "UNIQUE constraint failed", PostgreSQL "violates unique constraint".
    EXPECT_TRUE(writer.error()->find("UNIQUE") != std::string::npos ||
                writer.error()->find("unique") != std::string::npos)
        << *writer.error();
    // Only the refused row is dropped: the first copy is in, and later samples still get through.
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 1);
    writer.push(samples[1]);
    EXPECT_TRUE(writer.flush());
    EXPECT_FALSE(writer.error());
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 2);
}

/// A second run in the fixture's database with `count` samples: deleting them frees pages for a writer
/// whose file may not grow.
std::int64_t run_with_samples(testing::StoreWithRun& fixture, std::size_t count) {
    const RunRecord other = fixture.store.begin_run(
        {fixture.patient.id, std::nullopt, fixture.run.plan_json, fixture.run.profile_json, "sim"});
    fixture.store.append(other.id, testing::logged_samples(count));
    return other.id;
}

SampleWriterOptions full_at(const std::filesystem::path& file, std::size_t max_kept_rows = 360000) {
    SampleWriterOptions options;
    options.flush_interval = std::chrono::milliseconds(10);
    options.max_kept_rows = max_kept_rows;
    options.max_page_count = testing::fill_to_the_last_page(file).page_count;
    return options;
}

TEST(SampleWriter, AFullDatabaseKeepsTheRowsRetriesThemAndNamesWhereTheyWouldGo) {
    const auto file = testing::temp_path("full.sqlite");
    auto fixture = testing::store_with_run(file);
    const std::int64_t other = run_with_samples(fixture, 3000);
    SampleWriter writer(file, fixture.run.id, full_at(file));
    const auto samples = testing::logged_samples(600);
    for (std::size_t i = 0; i < 500; ++i) {
        writer.push(samples[i]);
    }
    writer.push(RunEvent{0.5, EventKind::kNote, "kept"});
    EXPECT_FALSE(writer.flush());
    ASSERT_TRUE(writer.error());
    EXPECT_NE(writer.error()->find("full"), std::string::npos) << *writer.error();
    EXPECT_NE(writer.error()->find("kept in memory and retried"), std::string::npos) << *writer.error();
    const auto named = testing::recovery_files_named_in(*writer.error());
    ASSERT_EQ(named.size(), 1u) << *writer.error();
    EXPECT_EQ(named[0].parent_path(), file.parent_path()) << "beside the database first";
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 0);
    // Waiting in memory, and copied to the file as they arrive, each once: a process killed now loses none.
    EXPECT_EQ(testing::samples_in_recovery_file(named[0]), 500);
    for (std::size_t i = 500; i < samples.size(); ++i) {
        writer.push(samples[i]);
    }
    EXPECT_FALSE(writer.flush());
    EXPECT_EQ(testing::samples_in_recovery_file(named[0]), 600);
    // Space comes back (another run's samples deleted): the kept rows go in at the next try, in order, and
    // the copy is cut back to its header.
    testing::execute_sql(file, "DELETE FROM samples WHERE run_id = " + std::to_string(other));
    EXPECT_TRUE(writer.flush());
    EXPECT_FALSE(writer.error());
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 600);
    EXPECT_EQ(fixture.store.events(fixture.run.id).size(), 1u);
    EXPECT_EQ(testing::samples_in_recovery_file(named[0]), 0);
    writer.close();
    EXPECT_TRUE(writer.recovery().empty());
    EXPECT_FALSE(std::filesystem::exists(named[0])) << "a recovery file nothing went to is removed";
}

TEST(SampleWriter, WhatTheDatabaseStillRefusesAtCloseIsSavedAndReadsBackExactly) {
    const auto file = testing::temp_path("full-at-close.sqlite");
    auto fixture = testing::store_with_run(file);
    SampleWriter writer(file, fixture.run.id, full_at(file));
    const auto samples = testing::logged_samples(475, true);
    for (const LoggedSample& sample : samples) {
        writer.push(sample);
    }
    for (std::int64_t sequence = 0; sequence < 475; sequence += 2) {
        writer.push(Measurement{sequence, Eigen::Vector3d(0.25, 0.26, 0.27),
                                Eigen::Vector3d(0.01, 0.02, 0.03), DeviceReport{1.25, "moving", 4}});
    }
    const RunEvent stopped{4.75,
                           EventKind::kStop,
                           "the run log cannot be written (disk full)",
                           "stopped_log_failure",
                           {{"error", "disk full"}}};
    writer.push(stopped);
    writer.close();
    const RecoveryReport recovery = writer.recovery();
    ASSERT_EQ(recovery.files.size(), 1u);
    EXPECT_EQ(recovery.samples, 475);
    EXPECT_EQ(recovery.measurements, 238);
    EXPECT_EQ(recovery.events, 1);
    EXPECT_EQ(recovery.rows_lost, 0);
    ASSERT_TRUE(writer.error());
    EXPECT_NE(writer.error()->find(recovery.files[0].string()), std::string::npos) << *writer.error();
    struct stat status {};
    ASSERT_EQ(::stat(recovery.files[0].c_str(), &status), 0);
    EXPECT_EQ(status.st_mode & 07777, 0600u) << "the recovery file holds health data too";
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 0);

    // Read back into the run (the main connection has no size limit): every column as it was pushed.
    const RecoveredRows recovered = import_run_recovery(fixture.store, recovery.files[0]);
    EXPECT_EQ(recovered.run_id, fixture.run.id);
    EXPECT_EQ(recovered.samples, 475);
    EXPECT_EQ(recovered.measurements, 238);
    EXPECT_EQ(recovered.events, 1);
    ASSERT_EQ(fixture.store.events(fixture.run.id).size(), 1u);
    EXPECT_EQ(fixture.store.events(fixture.run.id)[0].event, stopped);  // its code and args too
    const std::vector<LoggedSample> read = fixture.store.samples(fixture.run.id);
    ASSERT_EQ(read.size(), samples.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
        EXPECT_EQ(read[i].commanded.t_s, samples[i].commanded.t_s);
        EXPECT_EQ(read[i].commanded.angles_rad, samples[i].commanded.angles_rad);
        EXPECT_EQ(read[i].commanded.angular_velocity_rad_s, samples[i].commanded.angular_velocity_rad_s);
        EXPECT_EQ(read[i].commanded.lengths_m, samples[i].commanded.lengths_m);
        EXPECT_EQ(read[i].commanded.leg_speeds_m_s, samples[i].commanded.leg_speeds_m_s);
        EXPECT_EQ(read[i].commanded.phase, samples[i].commanded.phase);
        if (i % 2 == 0) {
            EXPECT_EQ(*read[i].measured_lengths_m, Eigen::Vector3d(0.25, 0.26, 0.27));
            EXPECT_EQ(*read[i].device, (DeviceReport{1.25, "moving", 4}));
        } else {
            EXPECT_EQ(read[i].measured_lengths_m, samples[i].measured_lengths_m);
            EXPECT_EQ(read[i].measured_angles_rad, samples[i].measured_angles_rad);
            EXPECT_EQ(read[i].device, samples[i].device);
        }
    }
    EXPECT_EQ(fixture.store.events(fixture.run.id)[0].event.message, stopped.message);
    // Twice adds nothing: every row is there as the file has it.
    const RecoveredRows again = import_run_recovery(fixture.store, recovery.files[0]);
    EXPECT_EQ(again.samples + again.measurements + again.events, 0);
    EXPECT_EQ(again.samples_there, 475);
    EXPECT_EQ(again.measurements_there, 238);
    EXPECT_EQ(again.events_there, 1);
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 475);
    EXPECT_EQ(fixture.store.events(fixture.run.id).size(), 1u);
}

TEST(SampleWriter, MoreRowsThanItMayKeepGoToTheRecoveryFileAtOnceAndSoDoesEverythingAfter) {
    const auto file = testing::temp_path("full-spill.sqlite");
    auto fixture = testing::store_with_run(file);
    const std::int64_t other = run_with_samples(fixture, 3000);
    SampleWriter writer(file, fixture.run.id, full_at(file, 100));
    const auto samples = testing::logged_samples(520);
    for (std::size_t i = 0; i < 500; ++i) {
        writer.push(samples[i]);
    }
    EXPECT_FALSE(writer.flush());
    EXPECT_EQ(writer.recovery().samples, 500);
    ASSERT_TRUE(writer.error());
    EXPECT_NE(writer.error()->find("from then on is saved to"), std::string::npos) << *writer.error();
    // Space comes back, but feedback must stay with its samples: the rest goes to the file too.
    testing::execute_sql(file, "DELETE FROM samples WHERE run_id = " + std::to_string(other));
    for (std::size_t i = 500; i < samples.size(); ++i) {
        writer.push(samples[i]);
    }
    writer.push(Measurement{3, Eigen::Vector3d(0.2, 0.2, 0.2), std::nullopt, std::nullopt});
    writer.close();
    EXPECT_EQ(writer.recovery().samples, 520);
    EXPECT_EQ(writer.recovery().measurements, 1);
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 0);
    import_run_recovery(fixture.store, writer.recovery().files[0]);
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 520);
    EXPECT_EQ(*fixture.store.samples(fixture.run.id)[3].measured_lengths_m, Eigen::Vector3d(0.2, 0.2, 0.2));
}

TEST(SampleWriter, ARecoveryFileThatIsNotOneIsRefusedNamingTheLine) {
    auto fixture = testing::store_with_run(testing::temp_path("bad-recovery.sqlite"));
    const auto file = testing::temp_path("bad.recovery.jsonl");
    std::ofstream(file) << "{\"format\": \"talus-run-recovery\", \"version\": 1, \"run_id\": "
                        << fixture.run.id << "}\n{\"sample\": {\"sequence\": \"zero\"}}\n";
    try {
        import_run_recovery(fixture.store, file);
        ADD_FAILURE() << "imported";
    } catch (const StoreError& error) {
        EXPECT_NE(std::string(error.what()).find(file.string() + " line 2: 'sequence' is not a whole number"),
                  std::string::npos)
            << error.what();
    }
    std::ofstream(file) << "{\"format\": \"talus-run-recovery\", \"version\": 1, \"run_id\": 999}\n";
    EXPECT_THROW(import_run_recovery(fixture.store, file), StoreError);
    std::ofstream(file) << "not json\n";
    EXPECT_THROW(import_run_recovery(fixture.store, file), StoreError);
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 0);
}

TEST_P(SampleWriterOnBothBackends, RefusesARunThatDoesNotExist) {
    const auto file = fresh_location("norun.sqlite");
    auto fixture = testing::store_with_run(file);
    EXPECT_THROW(SampleWriter(file, fixture.run.id + 7), StoreError);
}

TEST_P(SampleWriterOnBothBackends, AReaderReadsWhileTheWriterWrites) {
    const auto file = fresh_location("concurrent.sqlite");
    auto fixture = testing::store_with_run(file);
    const auto samples = testing::logged_samples(1000);
    std::atomic<bool> done = false;
    std::int64_t reads = 0;
    std::int64_t last_count = 0;
    bool went_backwards = false;
    std::thread reader([&] {
        SessionStore store(file);  // its own connection
        while (!done) {
            const std::int64_t count = store.sample_count(fixture.run.id);
            went_backwards = went_backwards || count < last_count;
            last_count = count;
            store.runs();
            ++reads;
        }
    });
    {
        SampleWriter writer(file, fixture.run.id, {std::chrono::milliseconds(10)});
        for (const LoggedSample& sample : samples) {
            writer.push(sample);
            std::this_thread::sleep_for(500us);
        }
        EXPECT_TRUE(writer.flush());
    }
    done = true;
    reader.join();
    EXPECT_FALSE(went_backwards);
    EXPECT_GT(reads, 10);
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 1000);
}

TEST(SampleWriter, SigkillLosesAtMost200MsAndNeverCorruptsTheFile) {
    const auto file = testing::temp_path("killed.sqlite");
    std::int64_t run_id = 0;
    {
        auto fixture = testing::store_with_run(file);
        run_id = fixture.run.id;
    }
    // Samples pushed so far, shared with the child so that the parent reads it at the moment of the kill.
    auto* pushed = static_cast<std::atomic<std::int64_t>*>(mmap(nullptr, sizeof(std::atomic<std::int64_t>),
                                                                PROT_READ | PROT_WRITE,
                                                                MAP_SHARED | MAP_ANONYMOUS, -1, 0));
    ASSERT_NE(pushed, MAP_FAILED);
    new (pushed) std::atomic<std::int64_t>(0);
    const auto samples = testing::logged_samples(5000);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        SampleWriter writer(file, run_id);
        const auto start = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < samples.size(); ++i) {
            writer.push(samples[i]);
            pushed->store(static_cast<std::int64_t>(i + 1));
            std::this_thread::sleep_until(start + std::chrono::microseconds(1000 * (i + 1)));  // 1 kHz
        }
        std::this_thread::sleep_for(10s);  // never exits on its own before the kill
        _exit(0);
    }
    std::this_thread::sleep_for(1500ms);
    const std::int64_t pushed_at_kill = pushed->load();
    ASSERT_EQ(kill(child, SIGKILL), 0);
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status));
    munmap(pushed, sizeof(std::atomic<std::int64_t>));

    SessionStore store(file);
    EXPECT_EQ(store.integrity_check(), "ok");
    const std::int64_t rows = store.sample_count(run_id);
    EXPECT_GT(pushed_at_kill, 1000);
    EXPECT_LE(rows, pushed_at_kill);
    EXPECT_GE(rows, pushed_at_kill - 200) << "more than 200 ms (at 1 kHz) of samples lost";
    // What survived is a prefix of what was pushed, in order, with nothing torn.
    const auto read = store.samples(run_id);
    for (std::size_t i = 0; i < read.size(); ++i) {
        ASSERT_EQ(read[i].sequence, static_cast<std::int64_t>(i));
        ASSERT_EQ(read[i].commanded.lengths_m, samples[i].commanded.lengths_m);
    }
}

TEST(SampleWriter, AProcessKilledWhileTheDatabaseRefusesLeavesEveryWaitingRowToImport) {
    const auto folder = testing::temp_path("killed-outage");
    std::filesystem::create_directories(folder);
    const auto file = folder / "clinic.sqlite";
    std::int64_t run_id = 0;
    {
        auto fixture = testing::store_with_run(file);
        run_id = fixture.run.id;
    }
    auto* refused = static_cast<std::atomic<int>*>(
        mmap(nullptr, sizeof(std::atomic<int>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
    ASSERT_NE(refused, MAP_FAILED);
    new (refused) std::atomic<int>(0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        SampleWriter writer(file, run_id, full_at(file));
        for (const LoggedSample& sample : testing::logged_samples(500)) {
            writer.push(sample);
        }
        refused->store(writer.flush() ? 2 : 1);  // 1: refused, as a full disk or a server gone would
        std::this_thread::sleep_for(30s);        // never closes: killed first
        _exit(0);
    }
    for (int waited_ms = 0; refused->load() == 0 && waited_ms < 20000; waited_ms += 10) {
        std::this_thread::sleep_for(10ms);
    }
    const int said = refused->load();
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    munmap(refused, sizeof(std::atomic<int>));
    ASSERT_EQ(said, 1) << "the database should have refused the rows";

    const std::vector<PendingRecovery> waiting = find_run_recoveries(file);
    ASSERT_EQ(waiting.size(), 1u);
    EXPECT_FALSE(waiting[0].in_use) << "the killed process's lock went with it";
    SessionStore store(file);
    EXPECT_EQ(import_run_recovery(store, waiting[0].file).samples, 500);
    EXPECT_EQ(store.sample_count(run_id), 500);
    std::filesystem::remove(waiting[0].file);
}

TALUS_ON_BOTH_BACKENDS(SampleWriterOnBothBackends);

}  // namespace
}  // namespace talus::sessions
