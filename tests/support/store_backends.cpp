#include "support/store_backends.hpp"

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

#include <libpq-fe.h>

#include "support/temp_paths.hpp"

namespace talus::testing {

namespace {

std::string environment(const char* name, const std::string& otherwise) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0' ? std::string(value) : otherwise;
}

/// Runs one statement on the server from the environment; throws with the server's reason.
void run_on_server(const std::string& sql) {
    PGconn* connection = PQconnectdb("");  // every parameter from PGHOST, PGPORT, PGUSER, ...
    if (PQstatus(connection) != CONNECTION_OK) {
        const std::string reason = PQerrorMessage(connection);
        PQfinish(connection);
        throw std::runtime_error("cannot connect to the PostgreSQL server of the environment: " + reason);
    }
    PGresult* result = PQexec(connection, sql.c_str());
    const bool ok = PQresultStatus(result) == PGRES_COMMAND_OK;
    const std::string reason = PQresultErrorMessage(result);
    PQclear(result);
    PQfinish(connection);
    if (!ok) {
        throw std::runtime_error("'" + sql + "' failed: " + reason);
    }
}

}  // namespace

std::string missing_postgres_server() {
    if (std::getenv("PGHOST") == nullptr && std::getenv("PGPORT") == nullptr) {
        return "no PostgreSQL server: PGHOST and PGPORT are unset. ctest runs this program under "
               "pg_virtualenv "
               "(postgresql-common), which starts a throwaway PostgreSQL 15; by hand: pg_virtualenv -v 15 "
               "PROGRAM";
    }
    return {};
}

sessions::StoreLocation fresh_postgres_location() {
    if (const std::string missing = missing_postgres_server(); !missing.empty()) {
        throw std::runtime_error(missing);
    }
    static int made = 0;  // schemas made by this program; the cluster goes with them
    const std::string schema = "talus_test_" + std::to_string(::getpid()) + "_" + std::to_string(++made);
    run_on_server("CREATE SCHEMA " + schema);
    return sessions::StoreLocation::postgres_uri("postgresql:///" + environment("PGDATABASE", "postgres") +
                                                 "?options=-c%20search_path%3D" + schema);
}

void StoreBackendTest::SetUp() {
    if (backend() == sessions::StoreBackend::kPostgres) {
        if (const std::string missing = missing_postgres_server(); !missing.empty()) {
            FAIL() << missing;
        }
    }
}

sessions::StoreLocation StoreBackendTest::fresh_location(const std::string& file_name) const {
    if (backend() == sessions::StoreBackend::kSqlite) {
        return temp_path(file_name);
    }
    return fresh_postgres_location();
}

std::string backend_test_name(const ::testing::TestParamInfo<sessions::StoreBackend>& info) {
    return info.param == sessions::StoreBackend::kSqlite ? "Sqlite" : "Postgres";
}

}  // namespace talus::testing
