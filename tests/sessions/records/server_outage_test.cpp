// A run never waits on the network: when the PostgreSQL server goes away mid-run (stopped here, as a restart
// or a cut cable would take it), pushing goes on, the rows wait (and say so), and every one of them arrives
// once the server is back; the stores whose connections it dropped reconnect by themselves.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "talus/sessions/run_recovery.hpp"
#include "talus/sessions/sample_writer.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

/// Pushes samples [from, to) at 1 kHz, as a run's streamer would.
void push_run(SampleWriter& writer, const std::vector<LoggedSample>& samples, std::size_t from,
              std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
        writer.push(samples[i]);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}

TEST(ServerOutageOnPostgres, TheRunGoesOnWhileTheServerIsAwayAndEverySampleArrivesWhenItIsBack) {
    const StoreLocation server = testing::fresh_postgres_location();
    auto fixture = testing::store_with_run(server);
    const auto samples = testing::logged_samples(1500, true);
    SampleWriter writer(server, fixture.run.id);
    push_run(writer, samples, 0, 500);
    ASSERT_TRUE(writer.flush());
    EXPECT_EQ(writer.rows_waiting(), 0);

    testing::stop_postgres_server();
    push_run(writer, samples, 500, 1000);  // the server is away: every push still returns at once
    writer.push(RunEvent{0.9, EventKind::kNote, "while the server was away"});
    EXPECT_FALSE(writer.flush());
    ASSERT_TRUE(writer.error());
    EXPECT_NE(writer.error()->find("kept in memory and retried"), std::string::npos) << *writer.error();
    EXPECT_EQ(writer.rows_waiting(), 501);

    testing::start_postgres_server();
    push_run(writer, samples, 1000, 1500);
    bool flushed = false;
    for (int attempt = 0; attempt < 100 && !flushed; ++attempt) {
        flushed = writer.flush();
    }
    ASSERT_TRUE(flushed) << writer.error().value_or("");
    EXPECT_FALSE(writer.error()) << *writer.error();
    EXPECT_EQ(writer.rows_waiting(), 0);
    writer.close();
    EXPECT_TRUE(writer.recovery().empty());

    // The store that opened the run lost its connection too, and reads again on a new one.
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 1500);
    const auto stored = fixture.store.samples(fixture.run.id);
    ASSERT_EQ(stored.size(), samples.size());
    EXPECT_EQ(stored[777].measured_angles_rad, samples[777].measured_angles_rad);
    EXPECT_EQ(fixture.store.events(fixture.run.id).size(), 1u);
    fixture.store.finish_run(fixture.run.id, RunOutcome::kCompleted);
}

TEST(ServerOutageOnPostgres, RowsStillWaitingWhenTheRunIsClosedAreFoundForTheServerAndArriveOnImport) {
    const StoreLocation server = testing::fresh_postgres_location();
    auto fixture = testing::store_with_run(server);
    const auto samples = testing::logged_samples(600);
    std::vector<std::filesystem::path> files;
    {
        SampleWriter writer(server, fixture.run.id);
        push_run(writer, samples, 0, 200);
        ASSERT_TRUE(writer.flush());
        testing::stop_postgres_server();
        push_run(writer, samples, 200, 600);
        writer.close();  // the console closed during the outage: what waits in memory goes to a file
        files = writer.recovery().files;
        EXPECT_EQ(writer.recovery().samples, 400);
        EXPECT_EQ(writer.recovery().rows_lost, 0);
    }
    ASSERT_EQ(files.size(), 1u);
    EXPECT_EQ(files[0].filename().string().rfind("clinic-server.run-", 0), 0u) << files[0];
    const std::vector<PendingRecovery> pending = find_run_recoveries(server);
    ASSERT_EQ(pending.size(), 1u);
    EXPECT_EQ(pending[0].file, files[0]);
    EXPECT_EQ(pending[0].header.database, server.display()) << "the server's address, without a password";

    testing::start_postgres_server();
    EXPECT_EQ(import_run_recovery(fixture.store, files[0]).samples, 400);
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 600);
    std::filesystem::remove(files[0]);
}

TEST(ServerOutageOnPostgres, AStoreWhoseServerIsAwaySaysSoAndWorksOnceItIsBack) {
    const StoreLocation server = testing::fresh_postgres_location();
    SessionStore store(server);
    testing::stop_postgres_server();
    NewPatient fields;
    fields.code = "P-AWAY";
    try {
        store.add_patient(fields);
        ADD_FAILURE() << "a patient was added with the server away";
    } catch (const StoreError& error) {
        EXPECT_NE(std::string(error.what()).find("postgresql:///"), std::string::npos) << error.what();
    }
    testing::start_postgres_server();
    store.add_patient(fields);
    EXPECT_TRUE(store.patient_by_code("P-AWAY"));
}

}  // namespace
}  // namespace talus::sessions
