// check_database (talus-cli db check): the whole file read, what is damaged named, nothing changed.
#include "talus/sessions/database_check.hpp"

#include <sys/stat.h>

#include <fstream>

#include <gtest/gtest.h>

#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

TEST(DatabaseCheck, AnIntactFileIsIntact) {
    const auto file = testing::temp_path("intact.sqlite");
    {
        auto fixture = testing::store_with_run(file);
        fixture.store.append(fixture.run.id, testing::logged_samples(500, true));
    }
    const DatabaseCheck check = check_database(file);
    EXPECT_TRUE(check.intact());
    EXPECT_EQ(check.schema_version, kSchemaVersion);
    EXPECT_TRUE(check.integrity_problems.empty());
    EXPECT_TRUE(check.foreign_key_problems.empty());
    EXPECT_TRUE(check.warnings.empty());
}

TEST(DatabaseCheck, GarbageOverAPageOfSamplesIsNamedAndNothingChanges) {
    const auto file = testing::temp_path("damaged.sqlite");
    {
        auto fixture = testing::store_with_run(file);
        fixture.store.append(fixture.run.id, testing::logged_samples(20000, true));
    }
    const std::int64_t page = testing::corrupt_a_page_of(file, "samples");
    const std::string before = testing::file_bytes(file);
    const DatabaseCheck check = check_database(file);
    EXPECT_FALSE(check.intact());
    ASSERT_FALSE(check.integrity_problems.empty());
    bool names_the_page = false;
    for (const std::string& problem : check.integrity_problems) {
        names_the_page = names_the_page || problem.find("Page " + std::to_string(page)) != std::string::npos;
    }
    EXPECT_TRUE(names_the_page) << "page " << page << ": " << check.integrity_problems[0];
    EXPECT_EQ(testing::file_bytes(file), before);
}

TEST(DatabaseCheck, ARowWhoseReferenceLeadsNowhereIsNamed) {
    const auto file = testing::temp_path("orphan.sqlite");
    {
        auto fixture = testing::store_with_run(file);
        fixture.store.append(fixture.run.id, testing::logged_samples(3));
    }
    // An event for a run that does not exist, as a program without foreign keys could leave it.
    testing::execute_sql(
        file, "PRAGMA foreign_keys = OFF; INSERT INTO events (run_id, t_s, kind) VALUES (42, 0, 'note')");
    const DatabaseCheck check = check_database(file);
    EXPECT_FALSE(check.intact());
    ASSERT_EQ(check.foreign_key_problems.size(), 1u);
    EXPECT_NE(check.foreign_key_problems[0].find("events"), std::string::npos)
        << check.foreign_key_problems[0];
    EXPECT_NE(check.foreign_key_problems[0].find("runs row that does not exist"), std::string::npos);
}

TEST(DatabaseCheck, VersionsItDoesNotKnowAreSaidAndNotMigrated) {
    const auto file = testing::temp_path("versions.sqlite");
    { SessionStore store(file); }
    // One past what this program knows, so the test stays true as migrations are added.
    const int newer = kSchemaVersion + 1;
    testing::execute_sql(file, "PRAGMA user_version = " + std::to_string(newer));
    DatabaseCheck check = check_database(file);
    EXPECT_TRUE(check.intact());
    EXPECT_EQ(check.schema_version, newer);
    ASSERT_EQ(check.warnings.size(), 1u);
    EXPECT_NE(check.warnings[0].find("newer"), std::string::npos);
    testing::execute_sql(file, "PRAGMA user_version = -3");
    check = check_database(file);
    EXPECT_FALSE(check.intact());
    ASSERT_EQ(check.schema_problems.size(), 1u);
    EXPECT_NE(check.schema_problems[0].find("-3"), std::string::npos);

    const auto old = testing::temp_path("old.sqlite");
    testing::database_at_version(old, 2);
    check = check_database(old);
    EXPECT_TRUE(check.intact());
    EXPECT_EQ(check.schema_version, 2);
    bool says_it_is_older = false;
    for (const std::string& warning : check.warnings) {
        says_it_is_older = says_it_is_older || warning.find("migrates it") != std::string::npos;
    }
    EXPECT_TRUE(says_it_is_older);
    EXPECT_EQ(SessionStore(old, OpenCheck::kNone).schema_version(), kSchemaVersion);  // only opening migrates
}

TEST(DatabaseCheck, FilesThatAreNotDatabasesOrAreMissing) {
    const auto junk = testing::temp_path("junk.sqlite");
    std::ofstream(junk) << std::string(4096, 'x');
    const DatabaseCheck check = check_database(junk);
    EXPECT_FALSE(check.intact());
    EXPECT_FALSE(check.schema_version);
    ASSERT_EQ(check.schema_problems.size(), 1u);
    EXPECT_NE(check.schema_problems[0].find("not an SQLite database"), std::string::npos);
    EXPECT_EQ(testing::file_bytes(junk), std::string(4096, 'x'));
    const auto missing = testing::temp_path("missing.sqlite");
    EXPECT_THROW(check_database(missing), StoreError);
    EXPECT_FALSE(std::filesystem::exists(missing)) << "a check must not create the file";
}

TEST(DatabaseCheck, APermissionProblemIsAWarning) {
    const auto file = testing::temp_path("perm.sqlite");
    { SessionStore store(file); }
    ::chmod(file.c_str(), 0644);
    const DatabaseCheck check = check_database(file);
    EXPECT_TRUE(check.intact());
    ASSERT_EQ(check.warnings.size(), 1u);
    EXPECT_NE(check.warnings[0].find("0644"), std::string::npos);
}

}  // namespace
}  // namespace talus::sessions
