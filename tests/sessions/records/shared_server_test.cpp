// Two consoles on one PostgreSQL server at once: each logs its own run whole while the other logs too, a
// patient one adds is there for the other at once, and their audit entries chain one after the other
// whoever appends (the store takes the audit chain's advisory lock).
#include <thread>

#include <gtest/gtest.h>

#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "talus/sessions/sample_writer.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

/// A stand-in for the clinic's SHA-256 seal (clinic/audit_trail.hpp): what matters here is the chain.
std::string test_seal(const AuditEntry& entry) {
    return std::to_string(entry.id) + ":" + entry.previous_hash.substr(0, 8) + ":" + entry.detail;
}

TEST(SharedServerOnPostgres, APatientAddedOnOneConsoleIsSeenOnTheOther) {
    const StoreLocation server = testing::fresh_postgres_location();
    SessionStore first(server);
    SessionStore second(server);
    NewPatient fields;
    fields.code = "P-SHARED";
    first.add_patient(fields);
    const auto seen = second.patient_by_code("p-shared");
    ASSERT_TRUE(seen);
    EXPECT_EQ(seen->code, "P-SHARED");
    fields.code = "p-shared";  // the same code but for case, from the other console: refused there
    EXPECT_THROW(second.add_patient(fields), StoreError);
}

TEST(SharedServerOnPostgres, TwoRunsLoggedAtOnceAreBothKeptWhole) {
    const StoreLocation server = testing::fresh_postgres_location();
    auto first = testing::store_with_run(server, "P-A");
    auto second = testing::store_with_run(server, "P-B");
    const auto samples = testing::logged_samples(3000, true);
    auto log = [&](std::int64_t run_id) {
        SampleWriter writer(server, run_id);
        for (const LoggedSample& sample : samples) {
            writer.push(sample);
        }
        writer.push(RunEvent{1.0, EventKind::kNote, "logged"});
        EXPECT_TRUE(writer.flush());
        writer.close();
        EXPECT_FALSE(writer.error()) << *writer.error();
    };
    std::thread one(log, first.run.id);
    std::thread other(log, second.run.id);
    one.join();
    other.join();
    for (const std::int64_t run_id : {first.run.id, second.run.id}) {
        EXPECT_EQ(first.store.sample_count(run_id), 3000);
        EXPECT_EQ(second.store.events(run_id).size(), 1u);
    }
    EXPECT_EQ(second.store.samples(first.run.id).back().measured_angles_rad,
              samples.back().measured_angles_rad);
}

TEST(SharedServerOnPostgres, AuditEntriesFromTwoConsolesChainOneAfterTheOther) {
    const StoreLocation server = testing::fresh_postgres_location();
    auto append = [&](const std::string& console) {
        SessionStore store(server);
        store.set_audit_seal(AuditSeal(test_seal));
        for (int i = 0; i < 60; ++i) {
            store.record_audit({"patient_read", std::nullopt, console + " " + std::to_string(i)});
        }
    };
    std::thread one(append, "first");
    std::thread other(append, "second");
    one.join();
    other.join();
    const auto entries = SessionStore(server).audit_entries();
    ASSERT_EQ(entries.size(), 120u);
    EXPECT_EQ(entries.front().previous_hash, kAuditGenesisHash);
    for (std::size_t i = 1; i < entries.size(); ++i) {
        EXPECT_EQ(entries[i].id, entries[i - 1].id + 1);
        EXPECT_EQ(entries[i].previous_hash, entries[i - 1].hash) << "entry " << entries[i].id;
    }
}

TEST(SharedServerOnPostgres, TheConsolesLeastPrivilegedRoleOpensAnUpToDateDatabaseAndWorks) {
    // As docs/clinic-database.md deploys it: an administrative role owns the schema and runs the first open;
    // the consoles' role may read and write rows, only insert into the audit trail, and create nothing.
    const StoreLocation owned = testing::fresh_postgres_location();
    NewPatient patient;
    patient.code = "P-OWNER";
    SessionStore(owned).add_patient(patient);
    const std::string uri = owned.connection_uri();
    const std::string schema = uri.substr(uri.rfind("%3D") + 3);
    for (const std::string& grant :
         {std::string("DO $$ BEGIN CREATE ROLE talus_console LOGIN PASSWORD 'console-pw'; "
                      "EXCEPTION WHEN duplicate_object THEN NULL; END $$"),
          "GRANT USAGE ON SCHEMA " + schema + " TO talus_console",
          "GRANT SELECT, INSERT, UPDATE, DELETE ON ALL TABLES IN SCHEMA " + schema + " TO talus_console",
          "REVOKE UPDATE, DELETE ON " + schema + ".audit FROM talus_console",
          "REVOKE INSERT, UPDATE, DELETE ON " + schema + ".talus_schema FROM talus_console",
          "GRANT USAGE ON ALL SEQUENCES IN SCHEMA " + schema + " TO talus_console"}) {
        ASSERT_EQ(testing::sql_error(owned, grant), "") << grant;
    }
    const StoreLocation console = StoreLocation::postgres_uri(
        "postgresql://talus_console:console-pw@/" + uri.substr(std::string("postgresql:///").size()));
    ASSERT_NE(testing::sql_error(console, "CREATE TABLE " + schema + ".probe (x INTEGER)"), "")
        << "the role may not create tables";

    SessionStore store(console);  // refused before: "permission denied for schema" at every open
    store.set_audit_seal(AuditSeal(test_seal));
    patient.code = "P-CONSOLE";
    store.add_patient(patient);
    EXPECT_TRUE(store.patient_by_code("P-OWNER"));
    EXPECT_EQ(store.audit_entries().size(), 1u);
    EXPECT_EQ(store.schema_version(), kSchemaVersion);
}

}  // namespace
}  // namespace talus::sessions
