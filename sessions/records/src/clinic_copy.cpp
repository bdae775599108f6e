#include "talus/sessions/clinic_copy.hpp"

#include <sqlite3.h>

#include <array>
#include <system_error>

#include "postgres_connection.hpp"
#include "sqlite_connection.hpp"
#include "statement.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {

namespace {

/// Every table, parents before children (users and patients before what refers to them; runs before the
/// assessments measured in a jog run).
constexpr std::array<const char*, 12> kTables{"users",
                                              "patients",
                                              "plans",
                                              "runs",
                                              "rom_assessments",
                                              "events",
                                              "samples",
                                              "run_pain",
                                              "pain_events",
                                              "pain_stop_rules",
                                              "cait_assessments",
                                              "audit"};

/// The tables whose id the server hands out (an identity column), so their next id follows the copied ones.
bool has_identity(const std::string& table) {
    return table != "samples" && table != "run_pain" && table != "pain_stop_rules" && table != "audit";
}

/// The source's own statement (its values keep SQLite's types, which the copy binds as they are).
class SqliteRows {
  public:
    SqliteRows(sqlite3* db, const std::string& sql) : db_(db) {
        if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
            detail::throw_sqlite_error(db, "reading the file ('" + sql.substr(0, 60) + "')");
        }
    }
    ~SqliteRows() { sqlite3_finalize(statement_); }
    SqliteRows(const SqliteRows&) = delete;
    SqliteRows& operator=(const SqliteRows&) = delete;
    bool step() {
        const int status = sqlite3_step(statement_);
        if (status != SQLITE_ROW && status != SQLITE_DONE) {
            detail::throw_sqlite_error(db_, "reading the file");
        }
        return status == SQLITE_ROW;
    }
    sqlite3_stmt* get() const { return statement_; }

  private:
    sqlite3* db_;
    sqlite3_stmt* statement_ = nullptr;
};

std::vector<std::string> columns_of(sqlite3* db, const std::string& table) {
    SqliteRows info(db, "SELECT name FROM pragma_table_info('" + table + "') ORDER BY cid");
    std::vector<std::string> columns;
    while (info.step()) {
        columns.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(info.get(), 0)));
    }
    return columns;
}

std::string joined(const std::vector<std::string>& words, const std::string& between) {
    std::string out;
    for (const std::string& word : words) {
        out += (out.empty() ? "" : between) + word;
    }
    return out;
}

std::string column_text(sqlite3_stmt* row, int column) {
    const auto* bytes = sqlite3_column_text(row, column);
    return bytes == nullptr ? std::string()
                            : std::string(reinterpret_cast<const char*>(bytes),
                                          static_cast<std::size_t>(sqlite3_column_bytes(row, column)));
}

std::int64_t count_rows(detail::Connection& db, const std::string& table) {
    detail::Statement count(db, "SELECT count(*) FROM " + table);
    count.step();
    return count.integer(0);
}

/// Row by row through one prepared INSERT, each value bound with the type SQLite kept it in.
void insert_rows(sqlite3* source, detail::Connection& target, const std::string& table,
                 const std::vector<std::string>& columns) {
    std::string placeholders;
    for (std::size_t i = 1; i <= columns.size(); ++i) {
        placeholders += (i == 1 ? "?" : ", ?") + std::to_string(i);
    }
    detail::Statement insert(
        target, "INSERT INTO " + table + " (" + joined(columns, ", ") + ") VALUES (" + placeholders + ")");
    SqliteRows rows(source, "SELECT " + joined(columns, ", ") + " FROM " + table + " ORDER BY rowid");
    while (rows.step()) {
        for (int column = 0; column < static_cast<int>(columns.size()); ++column) {
            switch (sqlite3_column_type(rows.get(), column)) {
                case SQLITE_INTEGER:
                    insert.bind(column + 1,
                                static_cast<std::int64_t>(sqlite3_column_int64(rows.get(), column)));
                    break;
                case SQLITE_FLOAT:
                    insert.bind(column + 1, sqlite3_column_double(rows.get(), column));
                    break;
                case SQLITE_NULL:
                    break;  // unbound: NULL of the column's type
                default:
                    insert.bind(column + 1, column_text(rows.get(), column));
                    break;
            }
        }
        insert.run();
    }
}

/// One value in COPY's text format: \N for NULL, backslash escapes for what would end a field or a row.
void append_copy_value(std::string& line, sqlite3_stmt* row, int column) {
    switch (sqlite3_column_type(row, column)) {
        case SQLITE_NULL:
            line += detail::kCopyNull;
            return;
        case SQLITE_INTEGER:
            line += std::to_string(sqlite3_column_int64(row, column));
            return;
        case SQLITE_FLOAT:
            line += detail::float8_text(sqlite3_column_double(row, column));
            return;
        default:
            detail::append_copy_text(line, column_text(row, column));
    }
}

/// The samples (nearly every row of a clinic) by COPY FROM STDIN, in blocks of about a megabyte.
void copy_rows(sqlite3* source, detail::PostgresConnection& target, const std::string& table,
               const std::vector<std::string>& columns) {
    SqliteRows rows(source, "SELECT " + joined(columns, ", ") + " FROM " + table);
    target.copy_in(table + " (" + joined(columns, ", ") + ")", [&](std::string& block) {
        while (block.size() < (1u << 20)) {
            if (!rows.step()) {
                return false;
            }
            for (int column = 0; column < static_cast<int>(columns.size()); ++column) {
                if (column > 0) {
                    block += '\t';
                }
                append_copy_value(block, rows.get(), column);
            }
            block += '\n';
        }
        return true;
    });
}

std::unique_ptr<detail::SqliteConnection> open_source(const std::filesystem::path& file) {
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
        const std::string reason = db != nullptr ? sqlite3_errmsg(db) : "out of memory";
        sqlite3_close(db);
        throw StoreError(file.string() + ": cannot be opened: " + reason);
    }
    sqlite3_busy_timeout(db, 5000);
    return std::make_unique<detail::SqliteConnection>(db);
}

}  // namespace

std::int64_t ClinicCopy::rows(const std::string& table) const {
    for (const CopiedTable& copied : tables) {
        if (copied.table == table) {
            return copied.rows;
        }
    }
    return 0;
}

ClinicCopy copy_clinic(const StoreLocation& from, const StoreLocation& to) {
    if (!from.is_file()) {
        throw StoreError("db copy copies from a database file; " + from.display() + " is a server");
    }
    if (to.is_file()) {
        throw StoreError("db copy copies to a PostgreSQL server (postgresql://...); " + to.display() +
                         " is a file");
    }
    std::error_code missing;
    if (!std::filesystem::is_regular_file(from.file(), missing)) {
        throw StoreError("there is no clinic database at " + from.display() + "; nothing was copied");
    }
    // Opening checks the file and brings it to this program's schema, and makes the server's schema.
    { SessionStore source(from); }
    { SessionStore target(to); }
    const auto source = open_source(from.file());
    // One COPY of every sample a clinic holds may take minutes: no statement_timeout, but a server silent
    // for two minutes is given up on all the same (the transaction, and so the copy, is then undone).
    const StoreDeadlines bulk{std::chrono::milliseconds(0), std::chrono::milliseconds(5000),
                              std::chrono::milliseconds(120000), std::chrono::seconds(10)};
    detail::PostgresConnection target(to.connection_uri(), to.display(), bulk);

    std::string held;
    for (const char* table : kTables) {
        if (const std::int64_t rows = count_rows(target, table); rows > 0) {
            held += (held.empty() ? "" : ", ") + std::to_string(rows) + " rows in " + table;
        }
    }
    if (!held.empty()) {
        throw StoreError(to.display() + " is not empty (" + held +
                         "): db copy fills only an empty database and never merges two clinics; nothing was "
                         "copied");
    }

    ClinicCopy copy;
    detail::Transaction transaction(target);
    for (const char* table : kTables) {
        const std::vector<std::string> columns = columns_of(source->handle(), table);
        if (std::string(table) == "samples") {
            copy_rows(source->handle(), target, table, columns);
        } else {
            insert_rows(source->handle(), target, table, columns);
        }
        if (has_identity(table)) {
            detail::execute(target, std::string("SELECT setval(pg_get_serial_sequence('") + table +
                                        "', 'id'), (SELECT coalesce(max(id), 0) + 1 FROM " + table +
                                        "), false)");
        }
        const std::int64_t in_file = count_rows(*source, table);
        const std::int64_t on_server = count_rows(target, table);
        if (in_file != on_server) {
            throw StoreError(std::string("copying ") + table + ": the file holds " + std::to_string(in_file) +
                             " rows and the server took " + std::to_string(on_server) +
                             "; nothing was committed");
        }
        copy.tables.push_back({table, in_file});
    }
    transaction.commit();
    return copy;
}

}  // namespace talus::sessions
