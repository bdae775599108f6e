// A database that holds the run log up without refusing it, a lock another connection keeps on the samples
// or a server that stops answering, never blocks the writer without limit: its commit fails within its
// deadline as a refusal does, the rows it waits with are in the recovery file while it waits (so a process
// killed meanwhile loses none), and everything arrives once the database takes it again. Real time, a real
// SQLite file and a real PostgreSQL server; every wait is bounded.
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

#include <gtest/gtest.h>

#include "support/held_database.hpp"
#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/run_recorder.hpp"
#include "talus/sessions/run_recovery.hpp"
#include "talus/sessions/sample_writer.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

/// Polls `done` every 10 ms for at most `bound`; whether it came true.
bool within(std::chrono::milliseconds bound, const std::function<bool()>& done) {
    const auto deadline = Clock::now() + bound;
    while (!done()) {
        if (Clock::now() >= deadline) {
            return false;
        }
        std::this_thread::sleep_for(10ms);
    }
    return true;
}

/// Deadlines short enough for a test, long enough for a loaded machine's ordinary commit.
SampleWriterOptions short_deadlines(std::chrono::milliseconds lock = 1500ms) {
    SampleWriterOptions options;
    options.deadlines.statement = 3000ms;
    options.deadlines.lock = lock;
    options.deadlines.reply = 2000ms;
    options.deadlines.connect = 2s;
    options.spool_after = 100ms;
    return options;
}

/// The samples in the one recovery file that waits for `database`, 0 when there is none.
std::int64_t samples_waiting_in_a_file(const StoreLocation& database) {
    const std::vector<PendingRecovery> files = find_run_recoveries(database);
    return files.size() == 1 ? testing::samples_in_recovery_file(files[0].file) : 0;
}

class SampleWriterDeadlineOnBothBackends : public testing::StoreBackendTest {};

TEST_P(SampleWriterDeadlineOnBothBackends, ACommitWaitingForALockIsSpooledFailsInTimeAndArrivesAfter) {
    const auto database = fresh_location("locked.sqlite");
    auto fixture = testing::store_with_run(database);
    const auto samples = testing::logged_samples(300);
    SampleWriter writer(database, fixture.run.id, short_deadlines());
    writer.push(samples[0]);
    ASSERT_TRUE(writer.flush());

    auto lock = std::make_unique<testing::HeldSamplesLock>(database);
    const auto locked_at = Clock::now();
    for (std::size_t i = 1; i < samples.size(); ++i) {
        writer.push(samples[i]);
    }
    // Late, not failed yet: the rows are in the recovery file well before the lock deadline (1.5 s).
    EXPECT_TRUE(within(1000ms, [&] { return samples_waiting_in_a_file(database) == 299; }))
        << samples_waiting_in_a_file(database) << " samples spooled";
    EXPECT_EQ(writer.rows_waiting(), 299);
    // The commit gives up at its deadline, as a refusal would: said, and the rows wait.
    ASSERT_TRUE(within(5000ms, [&] { return writer.error().has_value(); })) << "the commit never gave up";
    EXPECT_LT(Clock::now() - locked_at, 4000ms);
    EXPECT_NE(writer.error()->find("kept in memory and retried"), std::string::npos) << *writer.error();
    EXPECT_EQ(writer.rows_waiting(), 299);
    EXPECT_EQ(samples_waiting_in_a_file(database), 299);

    lock.reset();
    ASSERT_TRUE(within(10000ms, [&] { return writer.rows_waiting() == 0; })) << writer.error().value_or("");
    EXPECT_EQ(samples_waiting_in_a_file(database), 0) << "the file goes back to its header";
    writer.close();
    EXPECT_TRUE(writer.recovery().empty());
    EXPECT_FALSE(writer.error()) << *writer.error();
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 300);
    EXPECT_TRUE(find_run_recoveries(database).empty());
}

TEST_P(SampleWriterDeadlineOnBothBackends, AProcessKilledWhileACommitWaitsForALockLeavesEveryRowToImport) {
    const auto database = backend() == StoreBackend::kSqlite
                              ? StoreLocation(testing::temp_path("killed-locked") / "clinic.sqlite")
                              : fresh_location("");
    if (database.is_file()) {
        std::filesystem::create_directories(database.file().parent_path());
    }
    std::int64_t run_id = 0;
    {
        auto fixture = testing::store_with_run(database);
        run_id = fixture.run.id;
    }
    // Shared with the child: its writer is open (1), the samples are locked (2); how many it pushed.
    struct Shared {
        std::atomic<int> stage{0};
        std::atomic<int> pushed{0};
    };
    auto* shared = static_cast<Shared*>(
        mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
    ASSERT_NE(shared, MAP_FAILED);
    new (shared) Shared();
    const auto samples = testing::logged_samples(1000);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        try {
            // Deadlines longer than the test: only what is spooled while the commit waits can survive.
            SampleWriterOptions options = short_deadlines(60s);
            options.deadlines.statement = 60s;
            options.deadlines.reply = 60s;
            SampleWriter writer(database, run_id, options);
            shared->stage = 1;
            for (int waited_ms = 0; shared->stage != 2 && waited_ms < 10000; waited_ms += 1) {
                std::this_thread::sleep_for(1ms);
            }
            const auto start = Clock::now();
            for (std::size_t i = 0; i < samples.size(); ++i) {
                writer.push(samples[i]);
                shared->pushed = static_cast<int>(i + 1);
                std::this_thread::sleep_until(start + std::chrono::microseconds(1000 * (i + 1)));  // 1 kHz
            }
            std::this_thread::sleep_for(30s);  // killed first
        } catch (...) {
        }
        _exit(0);
    }
    std::unique_ptr<testing::HeldSamplesLock> lock;
    if (within(10000ms, [&] { return shared->stage == 1; })) {
        lock = std::make_unique<testing::HeldSamplesLock>(database);
        shared->stage = 2;
    }
    const bool all_pushed = within(10000ms, [&] { return shared->pushed == 1000; });
    std::this_thread::sleep_for(500ms);  // more than the spool's bound and interval after the last push
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    munmap(shared, sizeof(Shared));
    lock.reset();
    ASSERT_TRUE(all_pushed);

    SessionStore store(database);
    EXPECT_EQ(store.sample_count(run_id), 0) << "the lock held every commit";
    const std::vector<PendingRecovery> waiting = find_run_recoveries(database);
    ASSERT_EQ(waiting.size(), 1u) << "nothing was spooled while the commit waited";
    EXPECT_FALSE(waiting[0].in_use) << "the killed process's lock went with it";
    EXPECT_EQ(import_run_recovery(store, waiting[0].file).samples, 1000);
    EXPECT_EQ(store.sample_count(run_id), 1000);
    std::filesystem::remove(waiting[0].file);
}

TALUS_ON_BOTH_BACKENDS(SampleWriterDeadlineOnBothBackends);

TEST(DeadlinesOnPostgres, AnOutagesBacklogGoesInThoughItIsMoreThanOneStatementCouldTakeInTime) {
    const StoreLocation server = testing::fresh_postgres_location();
    auto fixture = testing::store_with_run(server);
    StoreDeadlines deadlines;
    deadlines.statement = 600ms;  // one COPY of all of them takes about twice that
    SessionStore store(server, OpenCheck::kNone, deadlines);
    const auto backlog = testing::logged_samples(150000);
    store.append(fixture.run.id, backlog);
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 150000);
}

TEST(FrozenServerOnPostgres, ACommitToAServerThatStopsAnsweringFailsInTimeIsSpooledAndArrivesWhenItAnswers) {
    const StoreLocation server = testing::fresh_postgres_location();
    auto fixture = testing::store_with_run(server);
    const auto samples = testing::logged_samples(600);
    SampleWriter writer(server, fixture.run.id, short_deadlines());
    for (std::size_t i = 0; i < 100; ++i) {
        writer.push(samples[i]);
    }
    ASSERT_TRUE(writer.flush());

    auto frozen = std::make_unique<testing::FrozenPostgresServer>();
    const auto frozen_at = Clock::now();
    for (std::size_t i = 100; i < samples.size(); ++i) {
        writer.push(samples[i]);
    }
    // Its files are read without the server: the 500 rows are there while nothing answers.
    EXPECT_TRUE(within(1000ms, [&] { return samples_waiting_in_a_file(server) == 500; }))
        << samples_waiting_in_a_file(server) << " samples spooled";
    ASSERT_TRUE(within(6000ms, [&] { return writer.error().has_value(); })) << "the commit never gave up";
    EXPECT_LT(Clock::now() - frozen_at, 5000ms);
    EXPECT_NE(writer.error()->find("did not answer"), std::string::npos) << *writer.error();
    EXPECT_EQ(writer.rows_waiting(), 500);
    // Retried on a new connection, which the frozen server does not make either: still waiting, still
    // spooled.
    std::this_thread::sleep_for(3s);
    EXPECT_EQ(writer.rows_waiting(), 500);
    EXPECT_EQ(samples_waiting_in_a_file(server), 500);

    frozen.reset();
    ASSERT_TRUE(within(20000ms, [&] { return writer.rows_waiting() == 0; })) << writer.error().value_or("");
    writer.close();
    EXPECT_TRUE(writer.recovery().empty());
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 600);
    const auto stored = fixture.store.samples(fixture.run.id);
    ASSERT_EQ(stored.size(), 600u);
    EXPECT_EQ(stored[345].sequence, 345);
    EXPECT_TRUE(find_run_recoveries(server).empty());
}

TEST(FrozenServerOnPostgres, ClosingWhileTheServerIsFrozenIsBoundedAndSavesWhatWaits) {
    const StoreLocation server = testing::fresh_postgres_location();
    auto fixture = testing::store_with_run(server);
    const auto samples = testing::logged_samples(400);
    std::vector<std::filesystem::path> files;
    {
        SampleWriter writer(server, fixture.run.id, short_deadlines());
        for (std::size_t i = 0; i < 100; ++i) {
            writer.push(samples[i]);
        }
        ASSERT_TRUE(writer.flush());
        testing::FrozenPostgresServer frozen;
        for (std::size_t i = 100; i < samples.size(); ++i) {
            writer.push(samples[i]);
        }
        const auto closing = Clock::now();
        writer.close();  // the console closed, or the CLI's plan ended, while nothing answers
        EXPECT_LT(Clock::now() - closing, 10s) << "two commits' deadlines and a connect's, not forever";
        files = writer.recovery().files;
        EXPECT_EQ(writer.recovery().samples, 300);
        EXPECT_EQ(writer.recovery().rows_lost, 0);
    }
    ASSERT_EQ(files.size(), 1u);
    EXPECT_EQ(import_run_recovery(fixture.store, files[0]).samples, 300);
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 400);
    std::filesystem::remove(files[0]);
}

TEST(FrozenServerOnPostgres, ARunFinishedWhileTheServerIsFrozenEndsInBoundedTimeNamingWhereItsLogWent) {
    const StoreLocation server = testing::fresh_postgres_location();
    auto fixture = testing::store_with_run(server);
    StoreDeadlines console;  // the console's own store, with a test's deadlines
    console.statement = 2000ms;
    console.reply = 2000ms;
    console.connect = 2s;
    SessionStore store(server, OpenCheck::kQuick, console);
    RunRecorder recorder(
        store, {fixture.patient.id, std::nullopt, fixture.run.plan_json, fixture.run.profile_json, "sim"},
        short_deadlines());
    const auto samples = testing::logged_samples(300);
    for (std::size_t i = 0; i < 100; ++i) {
        recorder.writer().push(samples[i]);
    }
    ASSERT_TRUE(recorder.writer().flush());
    RecordedRun recorded;
    {
        testing::FrozenPostgresServer frozen;
        for (std::size_t i = 100; i < samples.size(); ++i) {
            recorder.writer().push(samples[i]);
        }
        const auto finishing = Clock::now();
        recorded = recorder.finish(RunOutcome::kCompleted);  // the plan's end, with nothing answering
        EXPECT_LT(Clock::now() - finishing, 15s) << "bounded by the deadlines, not by the server";
    }
    EXPECT_EQ(recorded.samples_recovered, 200);
    ASSERT_EQ(recorded.recovery_files.size(), 1u);
    ASSERT_TRUE(recorded.log_problem);
    EXPECT_NE(recorded.log_problem->find(recorded.recovery_files[0].string()), std::string::npos)
        << *recorded.log_problem;

    const RecoveredRows imported = import_run_recovery(fixture.store, recorded.recovery_files[0]);
    EXPECT_EQ(imported.samples, 200);
    EXPECT_EQ(fixture.store.sample_count(recorded.run_id), 300);
    EXPECT_EQ(fixture.store.run(recorded.run_id)->outcome, RunOutcome::kCompleted);
    std::filesystem::remove(recorded.recovery_files[0]);
}

}  // namespace
}  // namespace talus::sessions
