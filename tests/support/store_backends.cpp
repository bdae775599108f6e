#include "support/store_backends.hpp"

#include <sqlite3.h>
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

namespace {

/// A new schema's name, unique on the server (the cluster, and every schema in it, goes after the program).
std::string new_schema_name() {
    static int made = 0;
    return "talus_test_" + std::to_string(::getpid()) + "_" + std::to_string(++made);
}

std::string search_path_option(const std::string& schema) {
    return "?options=-c%20search_path%3D" + schema;
}

}  // namespace

sessions::StoreLocation fresh_postgres_location() {
    if (const std::string missing = missing_postgres_server(); !missing.empty()) {
        throw std::runtime_error(missing);
    }
    const std::string schema = new_schema_name();
    run_on_server("CREATE SCHEMA " + schema);
    return sessions::StoreLocation::postgres_uri("postgresql:///" + environment("PGDATABASE", "postgres") +
                                                 search_path_option(schema));
}

sessions::StoreLocation fresh_postgres_location_as(const std::string& role, const std::string& password) {
    if (const std::string missing = missing_postgres_server(); !missing.empty()) {
        throw std::runtime_error(missing);
    }
    const std::string schema = new_schema_name();
    run_on_server("DO $$ BEGIN CREATE ROLE " + role + " LOGIN PASSWORD '" + password +
                  "'; EXCEPTION WHEN duplicate_object THEN NULL; END $$");
    run_on_server("CREATE SCHEMA " + schema + " AUTHORIZATION " + role);
    return sessions::StoreLocation::postgres_uri("postgresql://" + role + ":" + password + "@/" +
                                                 environment("PGDATABASE", "postgres") +
                                                 search_path_option(schema));
}

namespace {

void control_server(const std::string& action) {
    const std::string command = "pg_ctlcluster 15 regress " + action + " >/dev/null 2>&1";
    if (std::system(command.c_str()) != 0) {
        throw std::runtime_error("'" + command + "' failed (is this program run under pg_virtualenv -v 15?)");
    }
}

}  // namespace

void stop_postgres_server() {
    control_server("stop -m fast");
}

void start_postgres_server() {
    control_server("start");
}

std::string sql_error(const sessions::StoreLocation& location, const std::string& sql) {
    if (location.is_file()) {
        sqlite3* db = nullptr;
        sqlite3_open(location.file().c_str(), &db);
        char* message = nullptr;
        const int status = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message);
        std::string error = status == SQLITE_OK ? "" : (message != nullptr ? message : "failed");
        sqlite3_free(message);
        sqlite3_close(db);
        return error;
    }
    PGconn* connection = PQconnectdb(location.connection_uri().c_str());
    if (PQstatus(connection) != CONNECTION_OK) {
        std::string error = PQerrorMessage(connection);
        PQfinish(connection);
        return "cannot connect: " + error;
    }
    PGresult* result = PQexec(connection, sql.c_str());
    const ExecStatusType status = PQresultStatus(result);
    std::string error =
        status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK ? "" : PQresultErrorMessage(result);
    PQclear(result);
    PQfinish(connection);
    return error;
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
