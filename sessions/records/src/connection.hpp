#pragma once
// Internal: what the store needs of a database connection, whichever the backend (SQLite or PostgreSQL):
// prepared statements with bound parameters, stepping through rows, column reads, transactions. The SQL is
// written once with SQLite's numbered parameters (?1, ?2, ...); the PostgreSQL connection turns them into
// $1, $2, ... Where the dialects differ (DDL, pragmas, the version record) the store asks backend().
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "talus/sessions/store_location.hpp"

namespace talus::sessions::detail {

/// The type of a bound value; a NULL is bound with the type it would have had (PostgreSQL must know the type
/// of every parameter when it prepares a statement, even one that is only compared with NULL).
enum class ValueType { kInteger, kReal, kText };

/// What made the last statement fail, as far as the store has to tell it apart.
enum class FailureKind { kNone, kUniqueViolation, kForeignKeyViolation, kOther };

/// One prepared statement of a connection (the backend's half of Statement).
class PreparedStatement {
  public:
    virtual ~PreparedStatement() = default;
    // Parameters are 1-based.
    virtual void bind_integer(int index, std::int64_t value) = 0;
    virtual void bind_real(int index, double value) = 0;
    virtual void bind_text(int index, std::string_view value) = 0;
    virtual void bind_null(int index, ValueType type) = 0;
    /// True while there is a row to read; the first call runs the statement.
    virtual bool step() = 0;
    /// Rows the statement changed (after stepping it to its end).
    virtual std::int64_t changes() const = 0;
    /// Ready to run again with new parameters.
    virtual void reset() = 0;
    // Columns are 0-based. A NULL reads as 0 or as empty text.
    virtual bool is_null(int column) const = 0;
    virtual std::int64_t integer(int column) const = 0;
    virtual double real(int column) const = 0;
    virtual std::string raw_text(int column) const = 0;
};

class Connection {
  public:
    virtual ~Connection() = default;
    virtual StoreBackend backend() const = 0;
    virtual std::unique_ptr<PreparedStatement> prepare(std::string_view sql) = 0;
    /// Runs SQL without parameters, possibly several statements (schema, pragmas).
    virtual void execute(const std::string& sql) = 0;
    /// A write transaction: SQLite takes the write lock at once (BEGIN IMMEDIATE), so that two connections
    /// never deadlock upgrading a read.
    virtual void begin() = 0;
    virtual void commit() = 0;
    virtual void rollback() noexcept = 0;
    /// Inside a transaction: no other connection appends to the audit trail until it ends (SQLite's write
    /// lock already holds every other writer; PostgreSQL takes a transaction-scoped advisory lock, since the
    /// program's role may not lock the table it may only insert into).
    virtual void lock_audit_chain() = 0;
    virtual FailureKind last_failure() const = 0;
    /// Called over and over (about every kWaitHookEvery) while a statement waits for the database: a lock,
    /// a slow or silent server. The sample writer spools its waiting rows from it. Empty for none.
    virtual void set_wait_hook(std::function<void()> hook) = 0;
};

/// How often a waiting statement calls its connection's wait hook.
inline constexpr std::chrono::milliseconds kWaitHookEvery{20};

}  // namespace talus::sessions::detail
