#include "sqlite_connection.hpp"

#include <algorithm>
#include <thread>

#include "talus/sessions/store_error.hpp"

namespace talus::sessions::detail {

bool is_damage(int sqlite_code) {
    const int primary = sqlite_code & 0xff;
    return primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB;
}

std::string damaged_message(const std::string& file, const std::string& found) {
    return file + " is damaged (" + found +
           "); nothing was changed. Check it with: talus-cli db check --db " + file;
}

void throw_sqlite_error(sqlite3* db, const std::string& doing) {
    const std::string reason = sqlite3_errmsg(db);
    if (is_damage(sqlite3_extended_errcode(db))) {
        const char* file = sqlite3_db_filename(db, "main");
        throw DamagedDatabaseError(
            damaged_message(file != nullptr ? file : "the database", doing + ": " + reason));
    }
    throw StoreError(doing + ": " + reason);
}

namespace {

class SqliteStatement final : public PreparedStatement {
  public:
    SqliteStatement(sqlite3* db, std::string_view sql) : db_(db) {
        if (sqlite3_prepare_v2(db, sql.data(), static_cast<int>(sql.size()), &statement_, nullptr) !=
            SQLITE_OK) {
            throw_sqlite_error(db, "preparing '" + std::string(sql.substr(0, 60)) + "'");
        }
    }
    ~SqliteStatement() override { sqlite3_finalize(statement_); }
    SqliteStatement(const SqliteStatement&) = delete;
    SqliteStatement& operator=(const SqliteStatement&) = delete;

    void bind_integer(int index, std::int64_t value) override {
        sqlite3_bind_int64(statement_, index, value);
    }
    void bind_real(int index, double value) override { sqlite3_bind_double(statement_, index, value); }
    void bind_text(int index, std::string_view value) override {
        sqlite3_bind_text(statement_, index, value.data(), static_cast<int>(value.size()), SQLITE_TRANSIENT);
    }
    void bind_null(int index, ValueType) override { sqlite3_bind_null(statement_, index); }

    bool step() override {
        const int status = sqlite3_step(statement_);
        if (status == SQLITE_ROW) {
            return true;
        }
        if (status == SQLITE_DONE) {
            changes_ = sqlite3_changes(db_);
            return false;
        }
        throw_sqlite_error(db_, "running '" + std::string(sqlite3_sql(statement_)).substr(0, 60) + "'");
    }
    std::int64_t changes() const override { return changes_; }
    void reset() override {
        sqlite3_reset(statement_);
        sqlite3_clear_bindings(statement_);
        changes_ = 0;
    }

    bool is_null(int column) const override { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }
    std::int64_t integer(int column) const override { return sqlite3_column_int64(statement_, column); }
    double real(int column) const override { return sqlite3_column_double(statement_, column); }
    std::string raw_text(int column) const override {
        const auto* bytes = sqlite3_column_text(statement_, column);
        return bytes == nullptr
                   ? std::string()
                   : std::string(reinterpret_cast<const char*>(bytes),
                                 static_cast<std::size_t>(sqlite3_column_bytes(statement_, column)));
    }

  private:
    sqlite3* db_;
    sqlite3_stmt* statement_ = nullptr;
    std::int64_t changes_ = 0;
};

}  // namespace

SqliteConnection::SqliteConnection(sqlite3* db, std::chrono::milliseconds lock_deadline)
    : db_(db), lock_deadline_(lock_deadline) {
    sqlite3_busy_handler(db_, &SqliteConnection::on_busy, this);
}

int SqliteConnection::on_busy(void* self, int attempts) {
    auto& connection = *static_cast<SqliteConnection*>(self);
    const auto now = std::chrono::steady_clock::now();
    if (attempts == 0) {
        connection.busy_since_ = now;
        connection.hook_called_ = now;
    }
    const auto left = connection.lock_deadline_ - (now - connection.busy_since_);
    if (left <= std::chrono::steady_clock::duration::zero()) {
        return 0;  // SQLITE_BUSY: the statement fails, as a refusal would
    }
    if (connection.wait_hook_ && now - connection.hook_called_ >= kWaitHookEvery) {
        connection.hook_called_ = now;
        connection.wait_hook_();
    }
    // Short steps: the lock is usually a reader's checkpoint or another writer's commit, gone in a moment.
    std::this_thread::sleep_for(
        std::min<std::chrono::steady_clock::duration>(left, std::chrono::milliseconds(2)));
    return 1;
}

SqliteConnection::~SqliteConnection() {
    sqlite3_close(db_);
}

std::unique_ptr<PreparedStatement> SqliteConnection::prepare(std::string_view sql) {
    return std::make_unique<SqliteStatement>(db_, sql);
}

void SqliteConnection::execute(const std::string& sql) {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
        const std::string reason = message != nullptr ? message : sqlite3_errmsg(db_);
        sqlite3_free(message);
        const std::string doing = "running '" + sql.substr(0, 60) + "'";
        if (is_damage(sqlite3_extended_errcode(db_))) {
            const char* file = sqlite3_db_filename(db_, "main");
            throw DamagedDatabaseError(
                damaged_message(file != nullptr ? file : "the database", doing + ": " + reason));
        }
        throw StoreError(doing + ": " + reason);
    }
}

void SqliteConnection::begin() {
    execute("BEGIN IMMEDIATE");
}

void SqliteConnection::commit() {
    execute("COMMIT");
}

void SqliteConnection::rollback() noexcept {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
}

FailureKind SqliteConnection::last_failure() const {
    switch (sqlite3_extended_errcode(db_)) {
        case SQLITE_OK:
        case SQLITE_ROW:
        case SQLITE_DONE:
            return FailureKind::kNone;
        case SQLITE_CONSTRAINT_UNIQUE:
        case SQLITE_CONSTRAINT_PRIMARYKEY:
            return FailureKind::kUniqueViolation;
        case SQLITE_CONSTRAINT_FOREIGNKEY:
            return FailureKind::kForeignKeyViolation;
        default:
            return FailureKind::kOther;
    }
}

}  // namespace talus::sessions::detail
