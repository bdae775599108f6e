// The store: patients, assessments, plans, runs; migrations forward, newer files refused, junk refused.
#include <sqlite3.h>

#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "schema.hpp"
#include "support/plans.hpp"
#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/patient_progress.hpp"
#include "talus/sessions/plan_json.hpp"

namespace talus::sessions {
namespace {

using testing::temp_path;

class SessionStoreOnBothBackends : public testing::StoreBackendTest {};

TEST(SessionStore, NewFileIsAtTheCurrentSchemaInWalMode) {
    const auto file = temp_path("new.sqlite");
    const SessionStore store(file);
    EXPECT_EQ(store.schema_version(), kSchemaVersion);
    EXPECT_EQ(store.integrity_check(), "ok");
    EXPECT_TRUE(std::filesystem::exists(file));
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    sqlite3_stmt* statement = nullptr;
    sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &statement, nullptr);
    ASSERT_EQ(sqlite3_step(statement), SQLITE_ROW);
    EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(statement, 0)), "wal");
    sqlite3_finalize(statement);
    sqlite3_close(db);
}

TEST(SessionStore, MigratesAVersionOneFileForwardKeepingItsRows) {
    const auto file = temp_path("v1.sqlite");
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    const std::string v1 = std::string(detail::kMigrations[0].sql) +
                           "INSERT INTO patients (code, created_at) VALUES ('OLD-1', '2025-01-01T00:00:00Z');"
                           "PRAGMA user_version = 1;";
    ASSERT_EQ(sqlite3_exec(db, v1.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);

    SessionStore store(file);
    EXPECT_EQ(store.schema_version(), kSchemaVersion);
    const auto patient = store.patient_by_code("OLD-1");
    ASSERT_TRUE(patient);
    // Version 2's and 3's columns are there: measured angles and device reports can be logged.
    NewRun run{patient->id, std::nullopt,
               plan_to_json(testing::single_exercise_plan(Movement::kEversion, 0, 5, 5)), "{\"name\": \"p\"}",
               "sim"};
    const RunRecord record = store.begin_run(run);
    std::vector<LoggedSample> samples = testing::logged_samples(4, true);
    store.append(record.id, samples);
    EXPECT_TRUE(store.samples(record.id)[1].measured_angles_rad);
    EXPECT_EQ(store.samples(record.id)[1].device, samples[1].device);
}

TEST(SessionStore, AccountsFromBeforeTheyCouldBeDisabledMayAllLogIn) {
    const auto file = temp_path("v10-users.sqlite");
    {
        SessionStore store(file);
        store.set_audit_seal(testing::test_audit_seal());
        store.add_user({"Ana", UserRole::kAdmin, "$argon2id$not-checked-here"});
    }
    testing::execute_sql(file,
                         "DROP TABLE talus_meta; DROP INDEX audit_by_action; ALTER TABLE users DROP COLUMN "
                         "disabled_at; PRAGMA user_version = 10;");
    SessionStore store(file);
    EXPECT_EQ(store.schema_version(), kSchemaVersion);
    const auto ana = store.user_by_name("Ana");
    ASSERT_TRUE(ana);
    EXPECT_TRUE(ana->may_log_in());
    EXPECT_EQ(ana->role, UserRole::kAdmin);
}

TEST(SessionStore, EventsFromBeforeCodesWereKeptMigrateWithTheirMessageAsTheirOnlyWords) {
    const auto file = temp_path("v9-events.sqlite");
    std::int64_t run_id = 0;
    {
        auto fixture = testing::store_with_run(file);
        run_id = fixture.run.id;
        fixture.store.add_event(run_id, RunEvent{1.0, EventKind::kNote, "completed"});
    }
    // A version 9 file: events had a message only (SQLite drops columns since 3.35), accounts could not be
    // disabled (version 11), and the database had no id (version 12).
    testing::execute_sql(file,
                         "ALTER TABLE events DROP COLUMN code; ALTER TABLE events DROP COLUMN args; "
                         "ALTER TABLE users DROP COLUMN disabled_at; DROP TABLE talus_meta; "
                         "DROP INDEX audit_by_action; PRAGMA user_version = 9;");
    SessionStore store(file);
    EXPECT_EQ(store.schema_version(), kSchemaVersion);
    const auto events = store.events(run_id);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].event.message, "completed");
    EXPECT_TRUE(events[0].event.code.empty());
    EXPECT_TRUE(events[0].event.args.empty());
    // Args another program wrote wrongly lose the args, never the event.
    testing::execute_sql(file, "UPDATE events SET code = 'completed', args = '[not json'");
    const auto garbled = store.events(run_id);
    ASSERT_EQ(garbled.size(), 1u);
    EXPECT_EQ(garbled[0].event.code, "completed");
    EXPECT_TRUE(garbled[0].event.args.empty());
    EXPECT_EQ(garbled[0].event.message, "completed");
    // An arg whose value is no text, number or truth (here a 100 000-deep array) is left out, the rest kept.
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    testing::execute_sql(file,
                         "UPDATE events SET args = '{\"deep\": " + deep + ", \"side\": \"left\", \"n\": 3}'");
    const auto deep_args = store.events(run_id);
    ASSERT_EQ(deep_args.size(), 1u);
    EXPECT_EQ(deep_args[0].event.args, (EventArgs{{"n", "3"}, {"side", "left"}}));
}

TEST_P(SessionStoreOnBothBackends, ADeviceReportArrivesWithItsMeasurementAndIsKeptAsSaid) {
    auto fixture = testing::store_with_run(fresh_location("device-report.sqlite"));
    std::vector<LoggedSample> samples = testing::logged_samples(3);
    for (LoggedSample& sample : samples) {
        sample.measured_lengths_m.reset();
        sample.device.reset();
    }
    fixture.store.append(fixture.run.id, samples);
    const DeviceReport faulted{12.345678, "faulted", 0x0a};
    const Measurement late{1, Eigen::Vector3d(0.25, 0.26, 0.27), std::nullopt, faulted};
    fixture.store.append(fixture.run.id, {}, std::span(&late, 1));
    const std::vector<LoggedSample> stored = fixture.store.samples(fixture.run.id);
    EXPECT_FALSE(stored[0].device);
    ASSERT_TRUE(stored[1].device);
    EXPECT_EQ(*stored[1].device, faulted);
    // A measurement without a report leaves the one already logged alone.
    const Measurement silent{1, Eigen::Vector3d(0.25, 0.26, 0.27), std::nullopt, std::nullopt};
    fixture.store.append(fixture.run.id, {}, std::span(&silent, 1));
    EXPECT_EQ(*fixture.store.samples(fixture.run.id)[1].device, faulted);
}

TEST_P(SessionStoreOnBothBackends, SamplesComeBackBitForBitWhateverTheirTextAndNumbersHold) {
    // On a server samples go by COPY, whose text format has its own escapes and NULL: every column must
    // read back as it went in, a device's state with tabs, line feeds, backslashes and bytes that are not
    // UTF-8 included (kept with U+FFFD, as by an INSERT).
    auto fixture = testing::store_with_run(fresh_location("copy-text.sqlite"));
    std::vector<LoggedSample> samples = testing::logged_samples(4, true);
    samples[0].device = DeviceReport{1.0 / 3.0, "tab\there\nline\\back\\N", 0xffffffffu};
    samples[1].device = DeviceReport{-0.0, std::string("bad \xff byte"), 0};
    samples[2].device.reset();
    samples[2].measured_lengths_m.reset();
    samples[3].commanded.t_s = 5e-324;  // the smallest double there is
    fixture.store.append(fixture.run.id, samples);
    const std::vector<LoggedSample> stored = fixture.store.samples(fixture.run.id);
    ASSERT_EQ(stored.size(), samples.size());
    EXPECT_EQ(stored[0].device, samples[0].device);
    EXPECT_EQ(stored[1].device->state, "bad \xef\xbf\xbd byte");
    EXPECT_FALSE(stored[2].device);
    EXPECT_FALSE(stored[2].measured_lengths_m);
    EXPECT_EQ(stored[3].commanded.t_s, 5e-324);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        EXPECT_EQ(stored[i].commanded.angles_rad, samples[i].commanded.angles_rad) << i;
        EXPECT_EQ(stored[i].commanded.leg_speeds_m_s, samples[i].commanded.leg_speeds_m_s) << i;
        EXPECT_EQ(stored[i].measured_angles_rad, samples[i].measured_angles_rad) << i;
        EXPECT_EQ(stored[i].commanded.phase, samples[i].commanded.phase) << i;
    }
    // A sequence logged twice is refused whole, and named as a duplicate, as an INSERT's would be.
    try {
        fixture.store.append(fixture.run.id, std::span(samples).subspan(3, 1));
        ADD_FAILURE() << "a sequence was logged twice";
    } catch (const StoreError& error) {
        const std::string what = error.what();
        EXPECT_TRUE(what.find("UNIQUE") != std::string::npos ||
                    what.find("duplicate key") != std::string::npos)
            << what;
    }
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 4);
}

TEST(SessionStore, RefusesAFileFromANewerProgram) {
    const auto file = temp_path("future.sqlite");
    { SessionStore store(file); }
    sqlite3* db = nullptr;
    sqlite3_open(file.c_str(), &db);
    sqlite3_exec(db, "PRAGMA user_version = 99", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    try {
        SessionStore store(file);
        ADD_FAILURE() << "opened";
    } catch (const StoreError& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find(file.string()), std::string::npos) << what;
        EXPECT_NE(what.find("99"), std::string::npos) << what;
    }
}

TEST(SessionStore, RefusesEveryVersionItDoesNotKnowAndWritesNothing) {
    for (const int version :
         {-1, -7, std::numeric_limits<int>::min(), kSchemaVersion + 1, std::numeric_limits<int>::max()}) {
        const auto file = temp_path("unknown" + std::to_string(version) + ".sqlite");
        {
            SessionStore store(file);
            store.add_patient(NewPatient{"P-1", "", std::nullopt, "", std::nullopt, ""});
        }
        testing::execute_sql(file, "PRAGMA user_version = " + std::to_string(version));
        const std::string before = testing::file_bytes(file);
        try {
            SessionStore store(file);
            ADD_FAILURE() << "opened at version " << version;
        } catch (const StoreError& error) {
            const std::string what = error.what();
            EXPECT_NE(what.find(file.string()), std::string::npos) << what;
            EXPECT_NE(what.find("schema version " + std::to_string(version)), std::string::npos) << what;
            EXPECT_NE(what.find("nothing was changed"), std::string::npos) << what;
        }
        EXPECT_EQ(testing::file_bytes(file), before) << "version " << version;
        EXPECT_FALSE(std::filesystem::exists(file.string() + "-wal"));
    }
}

TEST(SessionStore, RefusesAnSQLiteFileThatIsNotATalusOne) {
    const auto file = temp_path("other.sqlite");
    testing::execute_sql(file, "CREATE TABLE recipes (name TEXT); INSERT INTO recipes VALUES ('soup');");
    const std::string before = testing::file_bytes(file);
    try {
        SessionStore store(file);
        ADD_FAILURE() << "opened";
    } catch (const StoreError& error) {
        EXPECT_NE(std::string(error.what()).find("not a talus one"), std::string::npos) << error.what();
    }
    EXPECT_EQ(testing::file_bytes(file), before);
}

TEST(SessionStore, ADamagedPageIsFoundOnOpenAndNothingIsChanged) {
    const auto file = temp_path("damaged.sqlite");
    {
        auto fixture = testing::store_with_run(file);
        fixture.store.append(fixture.run.id, testing::logged_samples(20000, true));
    }
    const std::int64_t page = testing::corrupt_a_page_of(file, "samples");
    const std::string before = testing::file_bytes(file);
    try {
        SessionStore store(file);
        ADD_FAILURE() << "a file with garbage over page " << page << " was opened";
    } catch (const DamagedDatabaseError& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find(file.string() + " is damaged"), std::string::npos) << what;
        EXPECT_NE(what.find("quick_check"), std::string::npos) << what;
        EXPECT_NE(what.find("nothing was changed"), std::string::npos) << what;
        EXPECT_NE(what.find("talus-cli db check --db " + file.string()), std::string::npos) << what;
    }
    EXPECT_EQ(testing::file_bytes(file), before);
    // A second connection that skips the check still names the damage when it reads the page.
    SessionStore unchecked(file, OpenCheck::kNone);
    try {
        unchecked.samples(1);
        ADD_FAILURE() << "read a damaged page";
    } catch (const DamagedDatabaseError& error) {
        EXPECT_NE(std::string(error.what()).find("is damaged"), std::string::npos) << error.what();
    }
}

TEST(SessionStore, RefusesAFileThatIsNotADatabase) {
    const auto file = temp_path("junk.sqlite");
    std::ofstream(file) << std::string(4096, 'x');
    try {
        SessionStore store(file);
        ADD_FAILURE() << "opened";
    } catch (const StoreError& error) {
        EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
    }
    EXPECT_THROW(SessionStore("/proc/talus-cannot-exist/x.sqlite"), StoreError);
}

TEST_P(SessionStoreOnBothBackends, PatientsHaveUniqueCodes) {
    SessionStore store(fresh_location("patients.sqlite"));
    NewPatient patient{"P-1", "Ana", 1999, "football", Side::kLeft, "grade II"};
    const Patient added = store.add_patient(patient);
    EXPECT_GT(added.id, 0);
    EXPECT_EQ(added.code, "P-1");
    EXPECT_EQ(added.birth_year.value_or(0), 1999);
    EXPECT_EQ(added.injured_side, Side::kLeft);
    EXPECT_FALSE(added.created_at.empty());
    try {
        store.add_patient(patient);
        ADD_FAILURE() << "added twice";
    } catch (const StoreError& error) {
        EXPECT_NE(std::string(error.what()).find("'P-1' already exists"), std::string::npos) << error.what();
    }
    EXPECT_THROW(store.add_patient(NewPatient{}), StoreError);
    store.add_patient(NewPatient{"A-2", "", std::nullopt, "", std::nullopt, ""});
    const auto all = store.patients();
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].code, "A-2");  // by code
    Patient changed = added;
    changed.sport = "basketball";
    store.update_patient(changed);
    EXPECT_EQ(store.patient(added.id)->sport, "basketball");
    changed.code = "A-2";
    EXPECT_THROW(store.update_patient(changed), StoreError);
    EXPECT_FALSE(store.patient_by_code("nobody"));
}

TEST_P(SessionStoreOnBothBackends, AssessmentsOverTimeAndTheLatest) {
    SessionStore store(fresh_location("assessments.sqlite"));
    const Patient patient = store.add_patient(NewPatient{"P-1", "", std::nullopt, "", std::nullopt, ""});
    EXPECT_FALSE(store.latest_assessment(patient.id));
    store.add_assessment(patient.id, {{-5, 5}, {-10, 10}, {-2, 8}}, "week 1", "2026-01-01T10:00:00Z");
    store.add_assessment(patient.id, {{-8, 8}, {-15, 18}, {-5, 15}}, "week 3", "2026-01-15T10:00:00Z");
    const auto all = store.assessments(patient.id);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].notes, "week 1");
    EXPECT_DOUBLE_EQ(store.latest_assessment(patient.id)->pain_free.dorsiflexion.max_deg, 18.0);
    EXPECT_THROW(store.add_assessment(patient.id + 100, {}), StoreError);
    EXPECT_THROW(store.add_assessment(patient.id, {{5, -5}, {0, 1}, {0, 1}}), StoreError);
}

TEST_P(SessionStoreOnBothBackends, PlansForPatientsAndTemplates) {
    SessionStore store(fresh_location("plans.sqlite"));
    const Patient patient = store.add_patient(NewPatient{"P-1", "", std::nullopt, "", std::nullopt, ""});
    const SessionPlan plan = testing::single_exercise_plan(Movement::kEversion, 0, 8, 5);
    const StoredPlan saved = store.save_plan(plan, patient.id);
    store.save_plan(plan);
    EXPECT_EQ(store.plans(patient.id).size(), 1u);
    EXPECT_EQ(store.plans().size(), 1u);
    EXPECT_EQ(plan_to_json(parse_plan(store.plan(saved.id)->plan_json)), plan_to_json(plan));
    EXPECT_THROW(store.save_plan(plan, 999), StoreError);
    SessionPlan broken = plan;
    broken.exercises.clear();
    EXPECT_THROW(store.save_plan(broken), PlanError);
}

TEST_P(SessionStoreOnBothBackends, APlanSavedAgainUnderItsNameReplacesThePatientsEntry) {
    SessionStore store(fresh_location("plans-again.sqlite"));
    const Patient patient = store.add_patient(NewPatient{"P-1", "", std::nullopt, "", std::nullopt, ""});
    const Patient other = store.add_patient(NewPatient{"P-2", "", std::nullopt, "", std::nullopt, ""});
    SessionPlan plan = testing::single_exercise_plan(Movement::kEversion, 0, 8, 5);
    const StoredPlan first = store.save_plan(plan, patient.id);
    plan.exercises[0].to_deg = 6;
    const StoredPlan again = store.save_plan(plan, patient.id);
    EXPECT_EQ(again.id, first.id);
    ASSERT_EQ(store.plans(patient.id).size(), 1u);
    EXPECT_EQ(plan_to_json(parse_plan(store.plans(patient.id)[0].plan_json)), plan_to_json(plan));
    // Another name, another patient or a template is another entry.
    plan.name = "Week 2";
    EXPECT_NE(store.save_plan(plan, patient.id).id, first.id);
    EXPECT_EQ(store.plans(patient.id).size(), 2u);
    store.save_plan(plan, other.id);
    store.save_plan(plan);
    store.save_plan(plan);
    EXPECT_EQ(store.plans(other.id).size(), 1u);
    EXPECT_EQ(store.plans().size(), 2u);
}

TEST_P(SessionStoreOnBothBackends, RunsFreezeThePlanAndProfileAndRecordTheOutcome) {
    auto fixture = testing::store_with_run(fresh_location("runs.sqlite"));
    SessionStore& store = fixture.store;
    EXPECT_FALSE(fixture.run.outcome);
    EXPECT_EQ(fixture.run.patient_code, "P-001");
    EXPECT_EQ(fixture.run.plan_name, "test");
    store.add_event(fixture.run.id, {1.5, EventKind::kPause, ""});
    store.add_event(fixture.run.id, {2.5, EventKind::kNote, "patient reports no pain"});
    store.finish_run(fixture.run.id, RunOutcome::kEmergencyStop);
    const RunRecord finished = *store.run(fixture.run.id);
    EXPECT_EQ(finished.outcome, RunOutcome::kEmergencyStop);
    EXPECT_TRUE(finished.ended_at);
    const auto events = store.events(fixture.run.id);
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[1].event.message, "patient reports no pain");
    EXPECT_EQ(store.runs(fixture.patient.id).size(), 1u);
    EXPECT_EQ(store.runs(fixture.patient.id + 1).size(), 0u);
    EXPECT_THROW(store.finish_run(999, RunOutcome::kCompleted), StoreError);
    NewRun orphan{999, std::nullopt, finished.plan_json, finished.profile_json, "sim"};
    EXPECT_THROW(store.begin_run(orphan), StoreError);
    NewRun unfrozen{fixture.patient.id, std::nullopt, "not json", finished.profile_json, "sim"};
    EXPECT_THROW(store.begin_run(unfrozen), StoreError);
}

TEST_P(SessionStoreOnBothBackends, AnEventKeepsItsCodeAndArgsBesideItsMessage) {
    auto fixture = testing::store_with_run(fresh_location("event-codes.sqlite"));
    const RunEvent coded{2.0,
                         EventKind::kSpeed,
                         "speed 80 % of the plan's (was 100 %) at plan time 1.50 s",
                         "speed_changed",
                         {{"percent", "80"}, {"was_percent", "100"}, {"plan_time_s", "1.5"}}};
    const RunEvent free_note{3.0, EventKind::kNote, "patient reports no pain"};
    fixture.store.add_event(fixture.run.id, coded);
    fixture.store.add_event(fixture.run.id, free_note);
    const auto events = fixture.store.events(fixture.run.id);
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].event, coded);
    EXPECT_EQ(events[1].event, free_note);
    EXPECT_TRUE(events[1].event.code.empty());
    EXPECT_TRUE(events[1].event.args.empty());
}

TEST_P(SessionStoreOnBothBackends, SamplesRoundTripExactly) {
    auto fixture = testing::store_with_run(fresh_location("samples.sqlite"));
    const auto written = testing::logged_samples(500, true);
    fixture.store.append(fixture.run.id, written);
    const auto read = fixture.store.samples(fixture.run.id);
    ASSERT_EQ(read.size(), written.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
        EXPECT_EQ(read[i].sequence, written[i].sequence);
        EXPECT_EQ(read[i].commanded.angles_rad, written[i].commanded.angles_rad);
        EXPECT_EQ(read[i].commanded.lengths_m, written[i].commanded.lengths_m);
        EXPECT_EQ(read[i].commanded.leg_speeds_m_s, written[i].commanded.leg_speeds_m_s);
        EXPECT_EQ(read[i].commanded.phase, written[i].commanded.phase);
        EXPECT_EQ(read[i].measured_lengths_m.has_value(), written[i].measured_lengths_m.has_value());
    }
    // Feedback that arrives later fills in its sample.
    const Measurement late{0, Eigen::Vector3d(0.2, 0.21, 0.22), std::nullopt, std::nullopt};
    fixture.store.append(fixture.run.id, {}, std::span(&late, 1));
    EXPECT_EQ(*fixture.store.samples(fixture.run.id)[0].measured_lengths_m, late.lengths_m);
    // A sequence logged twice is refused, not silently overwritten.
    EXPECT_THROW(fixture.store.append(fixture.run.id, std::span(written.data(), 1)), StoreError);
    EXPECT_EQ(fixture.store.sample_count(fixture.run.id), 500);
}

TEST_P(SessionStoreOnBothBackends, ProgressShowsAssessmentsAndAchievedRanges) {
    auto fixture = testing::store_with_run(fresh_location("progress.sqlite"));
    fixture.store.add_assessment(fixture.patient.id, {{-5, 5}, {-10, 15}, {-2, 8}});
    fixture.store.append(fixture.run.id, testing::logged_samples(3000));
    fixture.store.finish_run(fixture.run.id, RunOutcome::kCompleted);
    const PatientProgress progress = patient_progress(fixture.store, fixture.patient.id);
    ASSERT_EQ(progress.assessments.size(), 1u);
    ASSERT_EQ(progress.runs.size(), 1u);
    EXPECT_FALSE(progress.runs[0].measured);
    EXPECT_NEAR(progress.runs[0].range.dorsiflexion.min_deg, -10.0, 1e-9);
    EXPECT_NEAR(progress.runs[0].range.dorsiflexion.max_deg, 15.0, 1e-9);
    EXPECT_NE(patient_progress_to_json(progress).find("\"completed\""), std::string::npos);
    EXPECT_THROW(patient_progress(fixture.store, 4242), StoreError);
}

TALUS_ON_BOTH_BACKENDS(SessionStoreOnBothBackends);

}  // namespace
}  // namespace talus::sessions
