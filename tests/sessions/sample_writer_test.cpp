// The batched writer: commits on its own within the flush interval, a reader can read while it writes,
// and a process killed with SIGKILL mid-run leaves an intact file missing at most 200 ms of samples.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include "store_fixtures.hpp"
#include "talus/sessions/sample_writer.hpp"
#include "test_profiles.hpp"

namespace talus::sessions {
namespace {

using namespace std::chrono_literals;

TEST(SampleWriter, CommitsWithinTheFlushIntervalWithoutBeingAsked) {
    const auto file = testing::temp_path("writer.sqlite");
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

TEST(SampleWriter, FlushWaitsForTheCommitAndLateFeedbackFillsItsSample) {
    const auto file = testing::temp_path("flush.sqlite");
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

TEST(SampleWriter, AFailedCommitIsReportedNotHidden) {
    const auto file = testing::temp_path("fail.sqlite");
    auto fixture = testing::store_with_run(file);
    SampleWriter writer(file, fixture.run.id);
    const auto samples = testing::logged_samples(2);
    writer.push(samples[0]);
    writer.push(samples[0]);  // the same sequence twice: the database refuses the batch
    EXPECT_FALSE(writer.flush());
    ASSERT_TRUE(writer.error());
    EXPECT_NE(writer.error()->find("UNIQUE"), std::string::npos) << *writer.error();
    // Only the refused row is dropped: the first copy is in, and later samples still get through.
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 1);
    writer.push(samples[1]);
    EXPECT_TRUE(writer.flush());
    EXPECT_FALSE(writer.error());
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 2);
}

TEST(SampleWriter, RefusesARunThatDoesNotExist) {
    const auto file = testing::temp_path("norun.sqlite");
    auto fixture = testing::store_with_run(file);
    EXPECT_THROW(SampleWriter(file, fixture.run.id + 7), StoreError);
}

TEST(SampleWriter, AReaderReadsWhileTheWriterWrites) {
    const auto file = testing::temp_path("concurrent.sqlite");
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

}  // namespace
}  // namespace talus::sessions
