// Run logs that wait outside the database: listed for the database they belong to, imported into their run
// on the clinician's word (the file then goes, the audit trail says so), and refused, whole, when their run
// is playing or is not in the database.
#include "talus/clinic/waiting_run_log.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/clinic/audit_trail.hpp"

namespace talus::clinic {
namespace {

struct ClinicWithAWaitingLog {
    explicit ClinicWithAWaitingLog(const std::string& name)
        : folder(testing::temp_path(name)),
          fixture((std::filesystem::create_directories(folder),
                   testing::store_with_run(folder / "clinic.sqlite"))),
          file(testing::recovery_file_of_a_full_database(folder / "clinic.sqlite", fixture.run.id, 250)) {
        seal_audit_trail(fixture.store);
    }
    std::filesystem::path folder;
    testing::StoreWithRun fixture;
    std::filesystem::path file;
};

TEST(WaitingRunLog, AFileOfThisDatabaseIsListedWithItsRunAndImportedIntoIt) {
    ClinicWithAWaitingLog clinic("waiting-import");
    const std::vector<WaitingRunLog> logs = waiting_run_logs(clinic.fixture.store, std::nullopt);
    ASSERT_EQ(logs.size(), 1u);
    EXPECT_EQ(logs[0].file.file, clinic.file);
    ASSERT_TRUE(logs[0].run);
    EXPECT_EQ(logs[0].run->patient_code, "P-001");
    EXPECT_EQ(logs[0].why_not_importable(), "");

    const ImportedRunLog imported = import_waiting_run_log(clinic.fixture.store, logs[0]);
    EXPECT_EQ(imported.rows.samples, 250);
    EXPECT_EQ(imported.file_not_removed, "");
    EXPECT_EQ(clinic.fixture.store.sample_count(clinic.fixture.run.id), 250);
    EXPECT_FALSE(std::filesystem::exists(clinic.file)) << "its rows are in the database: the file goes";
    EXPECT_TRUE(waiting_run_logs(clinic.fixture.store, std::nullopt).empty());
    const auto audit = clinic.fixture.store.audit_entries();
    ASSERT_FALSE(audit.empty());
    EXPECT_EQ(audit.back().action, "run_recovered");
    EXPECT_EQ(audit.back().patient_code, "P-001");
    EXPECT_NE(audit.back().detail.find("250 samples"), std::string::npos) << audit.back().detail;
}

TEST(WaitingRunLog, TheFileOfTheRunThatIsPlayingIsListedButNotImported) {
    ClinicWithAWaitingLog clinic("waiting-playing");
    const std::vector<WaitingRunLog> logs = waiting_run_logs(clinic.fixture.store, clinic.fixture.run.id);
    ASSERT_EQ(logs.size(), 1u);
    EXPECT_TRUE(logs[0].run_is_playing);
    EXPECT_NE(logs[0].why_not_importable().find("is playing now"), std::string::npos);
    EXPECT_THROW(import_waiting_run_log(clinic.fixture.store, logs[0]), sessions::StoreError);
    EXPECT_EQ(clinic.fixture.store.sample_count(clinic.fixture.run.id), 0);
    EXPECT_TRUE(std::filesystem::exists(clinic.file));
}

TEST(WaitingRunLog, AFileWhoseRunIsNotInTheDatabaseSaysSoAndStays) {
    ClinicWithAWaitingLog clinic("waiting-no-run");
    // The database was put back from a copy made before the run began.
    testing::execute_sql(clinic.folder / "clinic.sqlite",
                         "DELETE FROM samples; DELETE FROM events; DELETE FROM runs WHERE id = " +
                             std::to_string(clinic.fixture.run.id));
    const std::vector<WaitingRunLog> logs = waiting_run_logs(clinic.fixture.store, std::nullopt);
    ASSERT_EQ(logs.size(), 1u);
    EXPECT_FALSE(logs[0].run);
    EXPECT_NE(logs[0].why_not_importable().find("is not in this database"), std::string::npos);
    try {
        import_waiting_run_log(clinic.fixture.store, logs[0]);
        ADD_FAILURE() << "imported";
    } catch (const sessions::StoreError& error) {
        EXPECT_NE(std::string(error.what()).find(clinic.file.string() + ": nothing was imported"),
                  std::string::npos)
            << error.what();
    }
    EXPECT_TRUE(std::filesystem::exists(clinic.file));
}

}  // namespace
}  // namespace talus::clinic
