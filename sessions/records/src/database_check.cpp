#include "talus/sessions/database_check.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>

#include "account_seal.hpp"
#include "case_folding.hpp"
#include "sqlite_connection.hpp"
#include "statement.hpp"
#include "talus/sessions/patient.hpp"
#include "talus/sessions/session_store.hpp"
#include "utf8_text.hpp"

namespace talus::sessions {
namespace {

using detail::Statement;

constexpr int kIntegrityFindingsShown = 100;

/// Opens the file for the check: read-write without create (a WAL database needs its -shm, which a read-only
/// connection cannot make; nothing is written), else read-only.
std::unique_ptr<detail::SqliteConnection> open_for_check(const std::filesystem::path& file) {
    sqlite3* db = nullptr;
    int status = sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr);
    if (status != SQLITE_OK) {
        sqlite3_close(db);
        db = nullptr;
        status = sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    }
    if (status != SQLITE_OK) {
        const std::string reason = db != nullptr ? sqlite3_errmsg(db) : "out of memory";
        sqlite3_close(db);
        throw StoreError(file.string() + ": cannot be opened: " + reason);
    }
    return std::make_unique<detail::SqliteConnection>(db);
}

void check_permissions(const std::filesystem::path& file, DatabaseCheck& check) {
    struct stat status {};
    if (::stat(file.c_str(), &status) == 0 && (status.st_mode & 0077) != 0) {
        char mode[8];
        std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(status.st_mode & 07777));
        check.warnings.push_back(file.string() + " is open to its group or to others (" + mode +
                                 "); it holds health data: the next talus that opens it makes it 0600");
    }
}

/// Every finding of a check pragma: its rows split into lines, without "ok" and without the "*** in
/// database main ***" heading; an error that stops the pragma is a finding too (in SQLite's words, not the
/// store's advice to run this very check).
std::vector<std::string> findings_of(sqlite3* db, const std::string& pragma) {
    std::vector<std::string> findings;
    sqlite3_stmt* statement = nullptr;
    int status = sqlite3_prepare_v2(db, pragma.c_str(), -1, &statement, nullptr);
    while (status == SQLITE_OK && (status = sqlite3_step(statement)) == SQLITE_ROW) {
        const auto* text = sqlite3_column_text(statement, 0);
        std::string row =
            detail::with_replacement_characters(text != nullptr ? reinterpret_cast<const char*>(text) : "");
        std::size_t start = 0;
        while (start <= row.size()) {
            const std::size_t end = std::min(row.find('\n', start), row.size());
            std::string line = row.substr(start, end - start);
            if (!line.empty() && line != "ok" && line != "*** in database main ***") {
                findings.push_back(std::move(line));
            }
            start = end + 1;
        }
        status = SQLITE_OK;
    }
    if (status != SQLITE_DONE) {
        findings.push_back(pragma + " stopped: " + sqlite3_errmsg(db));
    }
    sqlite3_finalize(statement);
    return findings;
}

void check_foreign_keys(detail::SqliteConnection& db, DatabaseCheck& check) {
    try {
        Statement statement(db, "PRAGMA foreign_key_check");
        while (statement.step()) {
            const std::string row =
                statement.is_null(1) ? "a row" : "row " + std::to_string(statement.integer(1));
            check.foreign_key_problems.push_back(statement.text(0) + ": " + row + " refers to a " +
                                                 statement.text(2) + " row that does not exist");
        }
    } catch (const StoreError& error) {
        check.foreign_key_problems.emplace_back(error.what());
    }
}

/// Codes of different patients that differ only in case (kept apart by migration 4), and text that is not
/// UTF-8 (written by a talus that did not check it).
void check_patients(detail::SqliteConnection& db, DatabaseCheck& check) {
    try {
        Statement select(db, "SELECT id, code, name, sport, notes FROM patients ORDER BY id");
        std::map<std::string, std::string> first_with_key;
        while (select.step()) {
            const std::string code = select.raw_text(1);
            const std::string id = std::to_string(select.integer(0));
            const auto [first, inserted] =
                first_with_key.emplace(patient_code_key(detail::with_replacement_characters(code)), code);
            if (!inserted) {
                check.warnings.push_back("patient " + detail::printable_quote(code) + " (id " + id +
                                         ") has the code of " + detail::printable_quote(first->second) +
                                         " but for case; rename one (talus-cli patients rename)");
            }
            const char* fields[] = {"code", "name", "sport", "notes"};
            for (int column = 1; column <= 4; ++column) {
                if (select.text_was_repaired(column)) {
                    check.warnings.push_back("patient id " + id + ": the " + fields[column - 1] +
                                             " is not valid UTF-8 (written by an older talus); it is shown "
                                             "with replacement characters until it is edited");
                }
            }
        }
    } catch (const StoreError& error) {
        check.integrity_problems.emplace_back(error.what());
    }
}

/// The audit table's triggers (from version 6) and the accounts against the trail (sealed from 12).
void check_audit(detail::SqliteConnection& db, int version, const AccountDigest& digest,
                 DatabaseCheck& check) {
    try {
        check.audit_problems = detail::audit_guard_problems(db);
        if (version >= kSchemaVersion) {
            for (std::string& problem : detail::account_seal_problems(db, digest)) {
                check.audit_problems.push_back(std::move(problem));
            }
            if (detail::accounts_seal_pending(db)) {
                check.warnings.push_back(
                    "its accounts are from before they were sealed into the audit trail: the next talus that "
                    "opens it seals them as they are");
            }
        } else if (auto deleted = detail::accounts_deleted_problem(db)) {
            check.audit_problems.push_back(std::move(*deleted));
        }
    } catch (const StoreError& error) {
        check.audit_problems.emplace_back(std::string("the audit trail and accounts cannot be read: ") +
                                          error.what());
    }
}

bool has_tables(detail::SqliteConnection& db) {
    try {
        Statement tables(db, "SELECT count(*) FROM sqlite_schema WHERE type = 'table'");
        return tables.step() && tables.integer(0) > 0;
    } catch (const StoreError&) {
        return false;  // integrity_check has said what is wrong with the schema
    }
}

}  // namespace

DatabaseCheck check_database(const std::filesystem::path& file, const AccountDigest& account_digest) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error)) {
        throw StoreError(file.string() + ": no such database file (db check reads a file; it creates none)");
    }
    DatabaseCheck check;
    check.file = file;
    check_permissions(file, check);
    const auto connection = open_for_check(file);
    detail::SqliteConnection& db = *connection;
    sqlite3_busy_timeout(db.handle(), 5000);
    try {
        Statement version(db, "PRAGMA user_version");
        check.schema_version = version.step() ? static_cast<int>(version.integer(0)) : 0;
    } catch (const StoreError& failure) {
        check.schema_problems.push_back("it is not an SQLite database, or its first page is damaged (" +
                                        std::string(failure.what()) + ")");
        return check;
    }
    const int version = *check.schema_version;
    if (version < 0) {
        check.schema_problems.push_back("schema version " + std::to_string(version) +
                                        " is not one talus ever writes");
    } else if (version > kSchemaVersion) {
        check.warnings.push_back("schema version " + std::to_string(version) +
                                 " is newer than this program's " + std::to_string(kSchemaVersion) +
                                 ": checked for damage only");
    } else if (version < kSchemaVersion) {
        check.warnings.push_back("schema version " + std::to_string(version) +
                                 " is older than this program's " + std::to_string(kSchemaVersion) +
                                 ": the next talus that opens it migrates it");
    }
    check.integrity_problems =
        findings_of(db.handle(), "PRAGMA integrity_check(" + std::to_string(kIntegrityFindingsShown) + ")");
    check_foreign_keys(db, check);
    if (version == 0 && has_tables(db)) {
        check.schema_problems.push_back(
            "it is an SQLite database but not a talus one (it has tables and no talus schema version)");
    } else if (version > 0 && version <= kSchemaVersion && check.integrity_problems.empty()) {
        check_patients(db, check);
        if (version >= 6) {
            check_audit(db, version, account_digest, check);
        }
    }
    return check;
}

}  // namespace talus::sessions
