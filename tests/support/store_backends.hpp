#pragma once
// The store's suites run against both backends: a test written with TEST_P on a StoreBackendTest fixture
// and instantiated with TALUS_ON_BOTH_BACKENDS runs once on an SQLite file (".../Sqlite") and once on a real
// PostgreSQL server (".../Postgres"), each time in a database of its own.
//
// The server is the one the test program was started with: PGHOST, PGPORT, PGUSER, PGDATABASE and
// PGPASSWORD as pg_virtualenv (postgresql-common) exports them; ctest starts one throwaway cluster per test
// program that way (tests/CMakeLists.txt). A Postgres test run without a server fails, saying so: it is
// never skipped.
#include <string>

#include <gtest/gtest.h>

#include "talus/sessions/store_location.hpp"

namespace talus::testing {

/// A fresh PostgreSQL database for the running test (a schema of its own on the server from the
/// environment: creating one costs a millisecond, a database a second). Throws std::runtime_error saying
/// how to get a server when there is none.
sessions::StoreLocation fresh_postgres_location();
/// The same, in a schema that `role` (made now, a login role with `password` and no other privilege) owns,
/// connected as that role: what a clinic's program role is, as against the superuser pg_virtualenv gives.
sessions::StoreLocation fresh_postgres_location_as(const std::string& role, const std::string& password);
/// Runs SQL on the database through the backend's own client, as the store's own connection would (the
/// superuser's on the test server); the database's message, or "" when it ran.
std::string sql_error(const sessions::StoreLocation& location, const std::string& sql);
/// Stops and starts again the server pg_virtualenv made (its cluster is always 15/regress), as a restart or a
/// network outage would take it away from every connection; throws std::runtime_error when pg_ctlcluster
/// fails.
void stop_postgres_server();
void start_postgres_server();
/// "no PostgreSQL server ..." when PGHOST and PGPORT are both unset, else empty.
std::string missing_postgres_server();

class StoreBackendTest : public ::testing::TestWithParam<sessions::StoreBackend> {
  protected:
    void SetUp() override;
    sessions::StoreBackend backend() const { return GetParam(); }
    /// A fresh file in the test's folder (temp_path), or a fresh PostgreSQL database.
    sessions::StoreLocation fresh_location(const std::string& file_name) const;
};

std::string backend_test_name(const ::testing::TestParamInfo<sessions::StoreBackend>& info);

}  // namespace talus::testing

#define TALUS_ON_BOTH_BACKENDS(suite)                                                       \
    INSTANTIATE_TEST_SUITE_P(Backends, suite,                                               \
                             ::testing::Values(::talus::sessions::StoreBackend::kSqlite,    \
                                               ::talus::sessions::StoreBackend::kPostgres), \
                             ::talus::testing::backend_test_name)
