#pragma once
// Internal: the PostgreSQL backend of connection.hpp over libpq. Every statement is a server-side prepared
// statement, prepared once per connection and text (the SQL with ?N as $N, and the types of the first
// parameters bound) and reused after; values travel in libpq's text format, doubles with the digits that
// give the same double back.
//
// Nothing waits without limit (StoreDeadlines, docs/clinic-database.md#deadlines): the session runs with
// statement_timeout and lock_timeout, TCP keepalives find a peer gone quiet, and every exchange goes through
// libpq's non-blocking calls with a poll() deadline, so that a server that stops answering (a frozen
// process, no reset) fails the statement after `reply` as a refusal would; the connection is then dropped
// and made again before the next statement. No PQcancel on expiry: libpq 15's blocks on a frozen
// postmaster, and the server's own statement_timeout ends what the backend was doing.
#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <libpq-fe.h>

#include "connection.hpp"
#include "talus/sessions/store_deadlines.hpp"

namespace talus::sessions::detail {

class PostgresConnection final : public Connection {
  public:
    /// Connects; throws StoreError naming `shown` (the URI without its password) and the server's reason.
    PostgresConnection(const std::string& uri, const std::string& shown, StoreDeadlines deadlines = {});
    ~PostgresConnection() override;
    PostgresConnection(const PostgresConnection&) = delete;
    PostgresConnection& operator=(const PostgresConnection&) = delete;

    /// A connection the server dropped (restarted, network gone) or that missed its deadline is made again
    /// before the next statement, its prepared statements with it; throws StoreError when the server cannot
    /// be reached, or when the connection was lost inside a transaction (which is gone with it: nothing of
    /// it was kept).
    void ensure_connected();
    /// After a statement failed: whether it failed because the connection is gone outside a transaction,
    /// and so may be sent again once on a new connection (the server never ran it, or ran it alone). Never
    /// after a missed deadline, which throws at once: the server may still be running it.
    bool worth_sending_again() const {
        return (connection_ == nullptr || PQstatus(connection_) == CONNECTION_BAD) && !in_transaction_;
    }
    /// Sends one request with `send` (PQsendQuery and its kin) and waits for its results, each wait for the
    /// server within the reply deadline: the last result (the first failed one, if any), or the COPY IN
    /// result that starts a copy; null when it could not be sent (PQerrorMessage says why). A server silent
    /// past the deadline: the connection is dropped and a StoreError says so, naming `doing`.
    PGresult* round_trip(const std::function<int(PGconn*)>& send, const std::string& doing);
    /// The name of the prepared statement for this SQL and these parameter types, preparing it the first
    /// time.
    std::string prepared_name(const std::string& sql, const std::vector<Oid>& types);
    /// Throws StoreError for a result that is not `expected`, noting its SQLSTATE for last_failure().
    void check(PGresult* result, ExecStatusType expected, const std::string& doing);

    /// COPY `target` ("table (column, ...)") FROM STDIN: `next_block` fills a block of rows in COPY's text
    /// format (copy_text_field, a tab between fields, a line feed after each row) and returns false when
    /// there are no more. Inside the caller's transaction, if any. Throws StoreError with the server's reason
    /// (its SQLSTATE noted for last_failure(), so that a duplicate row is a kUniqueViolation as for an
    /// INSERT).
    void copy_in(const std::string& target, const std::function<bool(std::string& block)>& next_block);

    StoreBackend backend() const override { return StoreBackend::kPostgres; }
    std::unique_ptr<PreparedStatement> prepare(std::string_view sql) override;
    void execute(const std::string& sql) override;
    void begin() override;
    void commit() override;
    void rollback() noexcept override;
    void lock_audit_chain() override;
    FailureKind last_failure() const override { return last_failure_; }
    void set_wait_hook(std::function<void()> hook) override { wait_hook_ = std::move(hook); }

  private:
    using Clock = std::chrono::steady_clock;
    /// A new connection within the connect deadline, its session's timeouts set; throws StoreError.
    void connect();
    /// Until the socket is ready for `events` (POLLIN, POLLOUT); false at `deadline`. Calls the wait hook.
    bool wait_for_socket(short events, Clock::time_point deadline);
    // Each wait for the server has the reply deadline: a result that streams in for longer is no silence.
    /// Sends what libpq still buffers, reading meanwhile; throws when the server takes nothing for `reply`.
    void flush_within(const std::string& doing);
    /// Reads until a result is ready without blocking; throws when the server says nothing for `reply`.
    void await_result(const std::string& doing);
    /// The server missed the deadline: drops the connection and throws, naming what waited.
    [[noreturn]] void give_up(const std::string& doing);
    /// PQputCopyData or PQputCopyEnd (`put`) until libpq takes it; throws when the server takes nothing for
    /// `reply`.
    void put_copy(const std::function<int()>& put, const std::string& doing);

    std::string uri_;
    StoreDeadlines deadlines_;
    std::function<void()> wait_hook_;
    PGconn* connection_ = nullptr;
    std::string shown_;
    bool in_transaction_ = false;
    std::map<std::string, std::string> prepared_;  // SQL and types -> statement name
    FailureKind last_failure_ = FailureKind::kNone;
};

/// SQL with SQLite's ?N parameters as PostgreSQL's $N (outside quoted text).
std::string postgres_parameters(std::string_view sql);
/// The double as PostgreSQL's float8 reads it back exactly (NaN and the infinities by name).
std::string float8_text(double value);
/// Appends text as one field of COPY's text format: backslash escapes for what would end a field or a row.
void append_copy_text(std::string& line, std::string_view text);
/// COPY's NULL.
inline constexpr std::string_view kCopyNull = "\\N";

}  // namespace talus::sessions::detail
