#pragma once
// Internal: the SQLite backend of connection.hpp over one sqlite3 handle, which it closes. handle() is for
// what only SQLite has (pragmas, the file checks of database_check.cpp).
#include <sqlite3.h>

#include <chrono>
#include <functional>
#include <string>

#include "connection.hpp"

namespace talus::sessions::detail {

class SqliteConnection final : public Connection {
  public:
    /// Takes ownership of an open handle. A statement waits up to `lock_deadline` for another connection's
    /// lock (the busy handler), then fails with SQLITE_BUSY ("database is locked") like any refusal.
    explicit SqliteConnection(sqlite3* db, std::chrono::milliseconds lock_deadline = std::chrono::seconds(5));
    ~SqliteConnection() override;
    SqliteConnection(const SqliteConnection&) = delete;
    SqliteConnection& operator=(const SqliteConnection&) = delete;

    sqlite3* handle() const { return db_; }

    StoreBackend backend() const override { return StoreBackend::kSqlite; }
    std::unique_ptr<PreparedStatement> prepare(std::string_view sql) override;
    void execute(const std::string& sql) override;
    void begin() override;
    void commit() override;
    void rollback() noexcept override;
    void lock_audit_chain() override {}  // BEGIN IMMEDIATE holds every other writer off already
    FailureKind last_failure() const override;
    void set_wait_hook(std::function<void()> hook) override { wait_hook_ = std::move(hook); }

  private:
    /// sqlite3_busy_handler: waits in short steps, calling the wait hook, until the lock deadline.
    static int on_busy(void* self, int attempts);

    sqlite3* db_;
    std::chrono::milliseconds lock_deadline_;
    std::function<void()> wait_hook_;
    std::chrono::steady_clock::time_point busy_since_{};
    std::chrono::steady_clock::time_point hook_called_{};
};

/// Throws StoreError with SQLite's message; a damaged file (SQLITE_CORRUPT, SQLITE_NOTADB) is named as such,
/// with how to check it.
[[noreturn]] void throw_sqlite_error(sqlite3* db, const std::string& doing);
/// SQLITE_CORRUPT or SQLITE_NOTADB, extended or not.
bool is_damage(int sqlite_code);
/// "FILE is damaged (what was found); nothing was changed. Check it with: talus-cli db check --db FILE"
std::string damaged_message(const std::string& file, const std::string& found);

}  // namespace talus::sessions::detail
