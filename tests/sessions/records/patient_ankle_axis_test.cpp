// A patient's own ankle axis height: stored, changed and cleared with the patient, refused out of range
// naming the field, and read back from a file of the previous schema as "the profile's".
#include <sqlite3.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "schema.hpp"
#include "sqlite_connection.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

using testing::temp_path;

TEST(PatientAnkleAxis, StoredChangedAndClearedWithThePatient) {
    SessionStore store(temp_path("ankle_axis.sqlite"));
    NewPatient fields;
    fields.code = "A-1";
    fields.ankle_axis_height_m = 0.075;
    const Patient added = store.add_patient(fields);
    EXPECT_EQ(added.ankle_axis_height_m, 0.075);
    Patient changed = added;
    changed.ankle_axis_height_m = 0.09;
    store.update_patient(changed);
    EXPECT_EQ(store.patient(added.id)->ankle_axis_height_m, 0.09);
    changed.ankle_axis_height_m.reset();
    store.update_patient(changed);
    EXPECT_FALSE(store.patient(added.id)->ankle_axis_height_m.has_value());
    EXPECT_FALSE(store.add_patient(NewPatient{"A-2", "", std::nullopt, "", std::nullopt, ""})
                     .ankle_axis_height_m.has_value());
}

TEST(PatientAnkleAxis, OutOfRangeIsRefusedAndNothingIsWritten) {
    SessionStore store(temp_path("ankle_axis_refused.sqlite"));
    for (const double bad : {0.0, -0.05, 0.31, std::numeric_limits<double>::quiet_NaN()}) {
        NewPatient fields;
        fields.code = "B-1";
        fields.ankle_axis_height_m = bad;
        try {
            store.add_patient(fields);
            ADD_FAILURE() << "accepted " << bad;
        } catch (const StoreError& error) {
            EXPECT_NE(std::string(error.what()).find("ankle axis height"), std::string::npos) << error.what();
        }
    }
    EXPECT_TRUE(store.patients().empty());
    const Patient added = store.add_patient(NewPatient{"B-1", "", std::nullopt, "", std::nullopt, ""});
    Patient changed = added;
    changed.ankle_axis_height_m = 0.5;
    EXPECT_THROW(store.update_patient(changed), StoreError);
    EXPECT_FALSE(store.patient(added.id)->ankle_axis_height_m.has_value());
}

TEST(PatientAnkleAxis, APatientOfThePreviousSchemaHasNoneOfTheirOwn) {
    const auto file = temp_path("ankle_axis_previous.sqlite");
    sqlite3* handle = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &handle), SQLITE_OK);
    auto connection = std::make_unique<detail::SqliteConnection>(handle);  // closes the handle when reset
    sqlite3* db = connection->handle();
    // Every migration but the last, with their program steps, as the previous program left the file.
    std::vector<std::string> notes;
    for (std::size_t i = 0; i + 1 < detail::kMigrations.size(); ++i) {
        const std::string sql(detail::kMigrations[i].sql);
        ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
        if (detail::kMigrations[i].program_step != nullptr) {
            detail::kMigrations[i].program_step(*connection, notes);
        }
    }
    const std::string patient =
        "INSERT INTO patients (code, code_key, created_at) VALUES ('OLD-1', 'old-1', '2026-01-01T00:00:00Z');"
        "PRAGMA user_version = " +
        std::to_string(kSchemaVersion - 1) + ";";
    ASSERT_EQ(sqlite3_exec(db, patient.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    connection.reset();
    SessionStore store(file);
    EXPECT_EQ(store.schema_version(), kSchemaVersion);
    const auto old = store.patient_by_code("OLD-1");
    ASSERT_TRUE(old);
    EXPECT_FALSE(old->ankle_axis_height_m.has_value());
    Patient changed = *old;
    changed.ankle_axis_height_m = 0.08;
    store.update_patient(changed);
    EXPECT_EQ(store.patient_by_code("OLD-1")->ankle_axis_height_m, 0.08);
}

}  // namespace
}  // namespace talus::sessions
