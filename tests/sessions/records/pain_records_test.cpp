// Pain kept with each run: the ratings before and after (either may come later, neither outside 0-10, never
// for another patient's run), the Pain button's events with the foot's pose and their ratings, and the
// patient's stop rule; all of it in progress JSON, and a database from before it migrated with none.
#include <functional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "schema.hpp"
#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/patient_progress.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

void expect_refused(const std::function<void()>& write, const std::string& words) {
    try {
        write();
        ADD_FAILURE() << "not refused; expected: " << words;
    } catch (const StoreError& error) {
        EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    }
}

class PainRecordsOnBothBackends : public testing::StoreBackendTest {};

TEST_P(PainRecordsOnBothBackends, ARunKeepsItsPainBeforeAndAfterEachRecordedWhenKnown) {
    auto [store, patient, run] = testing::store_with_run(fresh_location("pain.sqlite"));
    EXPECT_FALSE(store.pain_ratings(run.id).before);
    store.record_pain(patient.id, run.id, {3, std::nullopt});
    store.record_pain(patient.id, run.id, {std::nullopt, 5});  // later: the before stays
    EXPECT_EQ(store.pain_ratings(run.id).before, 3);
    EXPECT_EQ(store.pain_ratings(run.id).after, 5);
    store.record_pain(patient.id, run.id, {2, std::nullopt});  // corrected
    EXPECT_EQ(store.pain_ratings(run.id).before, 2);
    EXPECT_EQ(store.pain_ratings(run.id).after, 5);
}

TEST_P(PainRecordsOnBothBackends, RatingsOutsideTheScaleAndOtherPatientsRunsAreRefusedNamingWhy) {
    auto [store, patient, run] = testing::store_with_run(fresh_location("pain-refused.sqlite"));
    NewPatient other_fields;
    other_fields.code = "P-OTHER";
    const Patient other = store.add_patient(other_fields);
    expect_refused(
        [&] {
            store.record_pain(patient.id, run.id, {11, std::nullopt});
        },
        "pain before must be a whole number from 0 to 10");
    expect_refused([&] { store.record_pain(patient.id, run.id, {std::nullopt, -1}); }, "pain after");
    expect_refused([&] { store.record_pain(patient.id, run.id, {}); }, "no pain rating given");
    expect_refused([&] { store.record_pain(other.id, run.id, {1, 1}); }, "is patient P-001's, not P-OTHER's");
    expect_refused([&] { store.record_pain(patient.id, run.id + 100, {1, 1}); }, "no run with id");
    EXPECT_FALSE(store.pain_ratings(run.id).before);
    EXPECT_FALSE(store.pain_ratings(run.id).after);
}

TEST_P(PainRecordsOnBothBackends, PainEventsKeepTheFootsPoseAndTheRatingRecordedForThem) {
    auto [store, patient, run] = testing::store_with_run(fresh_location("pain-events.sqlite"));
    NewPainEvent pressed;
    pressed.t_s = 12.5;
    pressed.commanded_deg = kinematics::Angles(1.0, 14.0, -3.0);
    pressed.measured_deg = kinematics::Angles(1.1, 13.8, -2.9);
    const PainEvent first = store.add_pain_event(run.id, pressed);
    NewPainEvent unmeasured;
    unmeasured.t_s = 30.0;
    unmeasured.commanded_deg = kinematics::Angles(0.0, -8.0, 0.0);
    store.add_pain_event(run.id, unmeasured);
    store.rate_pain_event(first.id, 6);
    expect_refused([&] { store.rate_pain_event(first.id, 12); }, "from 0 to 10");
    expect_refused([&] { store.rate_pain_event(first.id + 100, 2); }, "no pain event");

    const auto events = store.pain_events(run.id);
    ASSERT_EQ(events.size(), 2u);
    EXPECT_DOUBLE_EQ(events[0].t_s, 12.5);
    EXPECT_EQ(events[0].commanded_deg, kinematics::Angles(1.0, 14.0, -3.0));
    ASSERT_TRUE(events[0].measured_deg);
    EXPECT_EQ(*events[0].measured_deg, kinematics::Angles(1.1, 13.8, -2.9));
    EXPECT_EQ(events[0].rating, 6);
    EXPECT_FALSE(events[1].measured_deg);
    EXPECT_FALSE(events[1].rating);
}

TEST_P(PainRecordsOnBothBackends, TheStopRuleIsPerPatientNoneByDefaultAndOneToTen) {
    auto [store, patient, run] = testing::store_with_run(fresh_location("pain-rule.sqlite"));
    EXPECT_FALSE(store.pain_stop_rule(patient.id));
    store.set_pain_stop_rule(patient.id, 7);
    EXPECT_EQ(store.pain_stop_rule(patient.id), 7);
    expect_refused([&] { store.set_pain_stop_rule(patient.id, 0); }, "from 1 to 10");
    expect_refused([&] { store.set_pain_stop_rule(patient.id, 11); }, "from 1 to 10");
    EXPECT_EQ(store.pain_stop_rule(patient.id), 7);
    store.set_pain_stop_rule(patient.id, std::nullopt);
    EXPECT_FALSE(store.pain_stop_rule(patient.id));
    EXPECT_TRUE(pain_reaches_stop_rule(7, 7));
    EXPECT_FALSE(pain_reaches_stop_rule(6, 7));
    EXPECT_FALSE(pain_reaches_stop_rule(10, std::nullopt));
}

TEST_P(PainRecordsOnBothBackends, ProgressJsonListsEachRunsPainAndItsEvents) {
    auto [store, patient, run] = testing::store_with_run(fresh_location("pain-progress.sqlite"));
    const RunRecord unrated = store.begin_run(NewRun{patient.id, std::nullopt, run.plan_json,
                                                     run.profile_json, "sim", kinematics::FootSide::kLeft});
    store.record_pain(patient.id, run.id, {2, 4});
    NewPainEvent pressed;
    pressed.t_s = 3.0;
    pressed.commanded_deg = kinematics::Angles(0.0, 10.0, 5.0);
    store.rate_pain_event(store.add_pain_event(run.id, pressed).id, 5);
    store.set_pain_stop_rule(patient.id, 8);

    const auto json = nlohmann::json::parse(patient_progress_to_json(patient_progress(store, patient.id)));
    ASSERT_EQ(json["runs"].size(), 2u);
    const auto& rated = json["runs"][0]["run_id"] == run.id ? json["runs"][0] : json["runs"][1];
    const auto& other = json["runs"][0]["run_id"] == unrated.id ? json["runs"][0] : json["runs"][1];
    EXPECT_EQ(rated["pain_before"], 2);
    EXPECT_EQ(rated["pain_after"], 4);
    ASSERT_EQ(rated["pain_events"].size(), 1u);
    EXPECT_EQ(rated["pain_events"][0]["t_s"], 3.0);
    EXPECT_EQ(rated["pain_events"][0]["commanded"]["dorsiflexion_deg"], 10.0);
    EXPECT_EQ(rated["pain_events"][0]["commanded"]["eversion_deg"], 5.0);
    EXPECT_TRUE(rated["pain_events"][0]["measured"].is_null());
    EXPECT_EQ(rated["pain_events"][0]["rating"], 5);
    EXPECT_TRUE(other["pain_before"].is_null());
    EXPECT_TRUE(other["pain_after"].is_null());
    EXPECT_TRUE(other["pain_events"].empty());
    EXPECT_EQ(json["pain_stop_rule"], 8);
    EXPECT_TRUE(json["cait"].empty());
}

/// The schema version just before the migration that brought pain records (found by what it creates, so
/// that the test holds however the migrations are numbered).
int version_before_pain_records() {
    for (std::size_t i = 0; i < detail::kMigrations.size(); ++i) {
        if (detail::kMigrations[i].sql.find("CREATE TABLE run_pain") != std::string_view::npos) {
            return static_cast<int>(i);
        }
    }
    ADD_FAILURE() << "no migration creates run_pain";
    return 0;
}

TEST(PainRecords, ADatabaseFromBeforePainRecordsMigratesWithNoneAndTakesThem) {
    const auto file = testing::temp_path("before-pain.sqlite");
    testing::database_at_version(file, version_before_pain_records());
    testing::execute_sql(
        file,
        "INSERT INTO patients (code, code_key, created_at) VALUES ('OLD', 'old', '2025-01-01');"
        "INSERT INTO runs (patient_id, plan_name, plan_json, profile_json, device, started_at) "
        "VALUES (1, 'p', '{}', '{}', 'sim', '2025-01-02');");
    SessionStore store(file);
    EXPECT_EQ(store.schema_version(), kSchemaVersion);
    EXPECT_FALSE(store.pain_ratings(1).before);
    EXPECT_TRUE(store.pain_events(1).empty());
    EXPECT_FALSE(store.pain_stop_rule(1));
    EXPECT_TRUE(store.cait_records(1).empty());
    store.record_pain(1, 1, {std::nullopt, 3});
    EXPECT_EQ(store.pain_ratings(1).after, 3);
    EXPECT_EQ(store.integrity_check(), "ok");
}

TALUS_ON_BOTH_BACKENDS(PainRecordsOnBothBackends);

}  // namespace
}  // namespace talus::sessions
