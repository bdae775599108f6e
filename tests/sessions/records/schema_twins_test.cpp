// The PostgreSQL schema is the SQLite one's twin: the same number of migrations (schema_postgres.hpp), the
// same version once opened, and the same tables with the same columns, so that every query written once
// reads the same rows from either.
#include <sqlite3.h>

#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <libpq-fe.h>

#include "schema.hpp"
#include "schema_postgres.hpp"
#include "support/store_backends.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

using Columns = std::map<std::string, std::set<std::string>>;  // table -> its columns

Columns sqlite_columns(const std::filesystem::path& file) {
    sqlite3* db = nullptr;
    sqlite3_open(file.c_str(), &db);
    sqlite3_stmt* select = nullptr;
    sqlite3_prepare_v2(db,
                       "SELECT m.name, c.name FROM sqlite_schema m, pragma_table_info(m.name) c "
                       "WHERE m.type = 'table'",
                       -1, &select, nullptr);
    Columns columns;
    while (sqlite3_step(select) == SQLITE_ROW) {
        columns[reinterpret_cast<const char*>(sqlite3_column_text(select, 0))].insert(
            reinterpret_cast<const char*>(sqlite3_column_text(select, 1)));
    }
    sqlite3_finalize(select);
    sqlite3_close(db);
    return columns;
}

Columns postgres_columns(const StoreLocation& location) {
    PGconn* connection = PQconnectdb(location.connection_uri().c_str());
    PGresult* result = PQexec(connection,
                              "SELECT table_name, column_name FROM information_schema.columns "
                              "WHERE table_schema = current_schema() AND table_name <> 'talus_schema'");
    Columns columns;
    for (int row = 0; row < PQntuples(result); ++row) {
        columns[PQgetvalue(result, row, 0)].insert(PQgetvalue(result, row, 1));
    }
    PQclear(result);
    PQfinish(connection);
    return columns;
}

TEST(SchemaTwins, EveryMigrationHasItsPostgresTwinUnderTheSameNumber) {
    EXPECT_EQ(detail::kMigrations.size(), static_cast<std::size_t>(kSchemaVersion));
    EXPECT_EQ(detail::kPostgresMigrations.size(), detail::kMigrations.size());
}

TEST(SchemaTwinsOnPostgres, BothBackendsHoldTheSameTablesAndColumnsAtTheCurrentVersion) {
    const auto file = testing::temp_path("twin.sqlite");
    const auto server = testing::fresh_postgres_location();
    EXPECT_EQ(SessionStore(file).schema_version(), kSchemaVersion);
    EXPECT_EQ(SessionStore(server).schema_version(), kSchemaVersion);
    const Columns in_sqlite = sqlite_columns(file);
    const Columns in_postgres = postgres_columns(server);
    EXPECT_FALSE(in_sqlite.empty());
    EXPECT_EQ(in_postgres, in_sqlite);
}

TEST(SchemaTwinsOnPostgres, ADatabaseWithOtherTablesOrANewerVersionIsRefusedAndLeftAlone) {
    const auto foreign = testing::fresh_postgres_location();
    ASSERT_EQ(testing::sql_error(foreign, "CREATE TABLE inventory (item TEXT)"), "");
    try {
        SessionStore store(foreign);
        ADD_FAILURE() << "opened a database that is not a talus one";
    } catch (const StoreError& error) {
        EXPECT_NE(std::string(error.what()).find("not a talus one"), std::string::npos) << error.what();
    }
    const auto newer = testing::fresh_postgres_location();
    { SessionStore store(newer); }
    ASSERT_EQ(testing::sql_error(newer, "UPDATE talus_schema SET version = version + 1"), "");
    try {
        SessionStore store(newer);
        ADD_FAILURE() << "opened a database from a newer talus";
    } catch (const StoreError& error) {
        EXPECT_NE(std::string(error.what()).find("newer than this program's"), std::string::npos)
            << error.what();
    }
}

}  // namespace
}  // namespace talus::sessions
