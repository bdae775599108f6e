#include "postgres_connection.hpp"

#include <poll.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <vector>

#include "talus/sessions/store_error.hpp"

namespace talus::sessions::detail {

namespace {

// Type OIDs of the parameters (pg_type.h): PostgreSQL must know each one when it prepares a statement.
constexpr Oid kUnknownOid = 0;
constexpr Oid kInt8Oid = 20;
constexpr Oid kTextOid = 25;
constexpr Oid kFloat8Oid = 701;

/// The audit chain's advisory lock: any number, the same in every talus ("talu" in ASCII).
constexpr std::int64_t kAuditChainLockKey = 0x74616c75;

std::string trimmed(std::string message) {
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) {
        message.pop_back();
    }
    return message;
}

Oid oid_of(ValueType type) {
    switch (type) {
        case ValueType::kInteger:
            return kInt8Oid;
        case ValueType::kReal:
            return kFloat8Oid;
        case ValueType::kText:
            break;
    }
    return kTextOid;
}

/// The highest ?N in the SQL (outside quoted text): how many parameters the statement takes.
int highest_parameter(std::string_view sql) {
    int highest = 0;
    bool quoted = false;
    for (std::size_t i = 0; i < sql.size(); ++i) {
        if (sql[i] == '\'') {
            quoted = !quoted;
        } else if (sql[i] == '?' && !quoted) {
            int number = 0;
            while (i + 1 < sql.size() && sql[i + 1] >= '0' && sql[i + 1] <= '9') {
                number = number * 10 + (sql[++i] - '0');
            }
            highest = std::max(highest, number);
        }
    }
    return highest;
}

bool succeeded(const PGresult* result) {
    const ExecStatusType status = PQresultStatus(result);
    return result != nullptr && (status == PGRES_TUPLES_OK || status == PGRES_COMMAND_OK);
}

class PostgresStatement final : public PreparedStatement {
  public:
    PostgresStatement(PostgresConnection& connection, std::string_view sql)
        : connection_(connection), sql_(postgres_parameters(sql)) {
        const auto count = static_cast<std::size_t>(highest_parameter(sql));
        values_.resize(count);
        types_.resize(count, kUnknownOid);
    }
    ~PostgresStatement() override { PQclear(result_); }
    PostgresStatement(const PostgresStatement&) = delete;
    PostgresStatement& operator=(const PostgresStatement&) = delete;

    void bind_integer(int index, std::int64_t value) override {
        set(index, ValueType::kInteger, std::to_string(value));
    }
    void bind_real(int index, double value) override { set(index, ValueType::kReal, float8_text(value)); }
    void bind_text(int index, std::string_view value) override {
        set(index, ValueType::kText, std::string(value));
    }
    void bind_null(int index, ValueType type) override { set(index, type, std::nullopt); }

    bool step() override {
        if (result_ == nullptr) {
            run();
        }
        return ++row_ < PQntuples(result_);
    }
    std::int64_t changes() const override {
        return result_ == nullptr ? 0 : std::strtoll(PQcmdTuples(result_), nullptr, 10);
    }
    void reset() override {
        PQclear(result_);
        result_ = nullptr;
        row_ = -1;
        for (auto& value : values_) {
            value.reset();
        }
        for (auto& type : types_) {
            type = kUnknownOid;  // a parameter left unbound is NULL of the type its place gives it
        }
    }

    bool is_null(int column) const override { return PQgetisnull(result_, row_, column) != 0; }
    std::int64_t integer(int column) const override {
        return std::strtoll(PQgetvalue(result_, row_, column), nullptr, 10);
    }
    double real(int column) const override { return std::strtod(PQgetvalue(result_, row_, column), nullptr); }
    std::string raw_text(int column) const override {
        return std::string(PQgetvalue(result_, row_, column),
                           static_cast<std::size_t>(PQgetlength(result_, row_, column)));
    }

  private:
    void set(int index, ValueType type, std::optional<std::string> value) {
        const auto slot = static_cast<std::size_t>(index - 1);
        if (index < 1 || values_.size() <= slot) {
            throw StoreError("parameter " + std::to_string(index) + " is not in '" + sql_.substr(0, 60) +
                             "'");
        }
        values_[slot] = std::move(value);
        types_[slot] = oid_of(type);
    }

    void run() {
        std::vector<const char*> pointers;
        pointers.reserve(values_.size());
        for (const auto& value : values_) {
            pointers.push_back(value ? value->c_str() : nullptr);
        }
        const std::string doing = "running '" + sql_.substr(0, 60) + "'";
        auto send = [&] {
            const std::string name = connection_.prepared_name(sql_, types_);
            return connection_.round_trip(
                [&](PGconn* server) {
                    return PQsendQueryPrepared(server, name.c_str(), static_cast<int>(pointers.size()),
                                               pointers.data(), nullptr, nullptr, 0);
                },
                doing);
        };
        result_ = send();
        if (!succeeded(result_) && connection_.worth_sending_again()) {
            PQclear(result_);
            result_ = nullptr;
            result_ = send();  // prepared_name reconnects first
        }
        const ExecStatusType status = PQresultStatus(result_);
        try {
            connection_.check(result_, status == PGRES_TUPLES_OK ? PGRES_TUPLES_OK : PGRES_COMMAND_OK, doing);
        } catch (...) {
            PQclear(result_);
            result_ = nullptr;
            throw;
        }
        row_ = -1;
    }

    PostgresConnection& connection_;
    std::string sql_;
    std::vector<std::optional<std::string>> values_;
    std::vector<Oid> types_;
    PGresult* result_ = nullptr;
    int row_ = -1;
};

}  // namespace

std::string postgres_parameters(std::string_view sql) {
    std::string out;
    out.reserve(sql.size());
    bool quoted = false;
    for (std::size_t i = 0; i < sql.size(); ++i) {
        const char c = sql[i];
        if (c == '\'') {
            quoted = !quoted;
        }
        const bool numbered = i + 1 < sql.size() && sql[i + 1] >= '0' && sql[i + 1] <= '9';
        out += (c == '?' && !quoted && numbered) ? '$' : c;
    }
    return out;
}

std::string float8_text(double value) {
    if (std::isnan(value)) {
        return "NaN";
    }
    if (std::isinf(value)) {
        return value > 0 ? "Infinity" : "-Infinity";
    }
    char text[32];
    const auto [end, error] = std::to_chars(text, text + sizeof text, value);
    return std::string(text, end);
}

PostgresConnection::PostgresConnection(const std::string& uri, const std::string& shown,
                                       StoreDeadlines deadlines)
    : uri_(uri), deadlines_(deadlines), shown_(shown) {
    try {
        connect();
    } catch (const StoreError& error) {
        throw StoreError(shown + ": cannot connect: " + error.what());
    }
}

PostgresConnection::~PostgresConnection() {
    PQfinish(connection_);
}

void PostgresConnection::connect() {
    PQfinish(connection_);
    prepared_.clear();  // they went with the server's session
    // Ours first, the URI's after them: a URI that sets one wins. Keepalives find a peer gone quiet while
    // idle; tcp_user_timeout bounds data the server never acknowledges; the client encoding is set in the
    // startup packet, since PQsetClientEncoding would block.
    const std::string connect_s = std::to_string(deadlines_.connect.count());
    const std::string unacknowledged_ms = std::to_string(deadlines_.reply.count());
    const char* keywords[] = {"connect_timeout",  "keepalives",
                              "keepalives_idle",  "keepalives_interval",
                              "keepalives_count", "tcp_user_timeout",
                              "client_encoding",  "fallback_application_name",
                              "dbname",           nullptr};
    const char* values[] = {connect_s.c_str(),         "1",    "5",     "2",          "3",
                            unacknowledged_ms.c_str(), "UTF8", "talus", uri_.c_str(), nullptr};
    connection_ = PQconnectStartParams(keywords, values, 1);
    if (connection_ == nullptr) {
        throw StoreError("out of memory");
    }
    std::chrono::seconds connect_deadline = deadlines_.connect;
    if (PQconninfoOption* options = PQconninfo(connection_)) {
        for (PQconninfoOption* option = options; option->keyword != nullptr; ++option) {
            // The URI's, if it sets one; never none (libpq's 0), and at least libpq's own 2 s.
            const long seconds = option->val != nullptr ? std::strtol(option->val, nullptr, 10) : 0;
            if (std::string_view(option->keyword) == "connect_timeout" && seconds > 0) {
                connect_deadline = std::chrono::seconds(std::max(2L, seconds));
            }
        }
        PQconninfoFree(options);
    }
    const auto deadline = Clock::now() + connect_deadline;
    PostgresPollingStatusType polling = PGRES_POLLING_WRITING;
    while (PQstatus(connection_) != CONNECTION_BAD && polling != PGRES_POLLING_OK &&
           polling != PGRES_POLLING_FAILED) {
        if (!wait_for_socket(polling == PGRES_POLLING_READING ? POLLIN : POLLOUT, deadline)) {
            PQfinish(connection_);
            connection_ = nullptr;
            throw StoreError("the server did not answer within " + std::to_string(connect_deadline.count()) +
                             " s");
        }
        polling = PQconnectPoll(connection_);
    }
    if (PQstatus(connection_) != CONNECTION_OK) {
        const std::string reason = trimmed(PQerrorMessage(connection_));
        PQfinish(connection_);
        connection_ = nullptr;
        throw StoreError(reason);
    }
    if (std::string_view(pg_encoding_to_char(PQclientEncoding(connection_))) != "UTF8") {
        PQfinish(connection_);
        connection_ = nullptr;
        throw StoreError("the server cannot talk UTF-8");
    }
    // Notices (NOTICE: relation exists...) are the server's, not the user's.
    PQsetNoticeProcessor(
        connection_, [](void*, const char*) {}, nullptr);
    PQsetnonblocking(connection_, 1);
    const std::string timeouts = "SET statement_timeout = " + std::to_string(deadlines_.statement.count()) +
                                 "; SET lock_timeout = " + std::to_string(deadlines_.lock.count());
    PGresult* set = round_trip([&](PGconn* server) { return PQsendQuery(server, timeouts.c_str()); },
                               "setting the session's timeouts");
    try {
        check(set, PGRES_COMMAND_OK, "setting the session's timeouts");
    } catch (...) {
        PQclear(set);
        PQfinish(connection_);  // never a session without its deadlines
        connection_ = nullptr;
        throw;
    }
    PQclear(set);
}

void PostgresConnection::ensure_connected() {
    if (connection_ != nullptr && PQstatus(connection_) == CONNECTION_OK) {
        return;
    }
    if (in_transaction_) {
        throw StoreError(
            shown_ + ": the connection to the server was lost inside a transaction; nothing of it was kept");
    }
    try {
        connect();
    } catch (const StoreError& error) {
        throw StoreError(shown_ + ": the server cannot be reached: " + error.what());
    }
}

bool PostgresConnection::wait_for_socket(short events, Clock::time_point deadline) {
    for (;;) {
        const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now());
        if (left.count() <= 0) {
            return false;
        }
        pollfd socket{PQsocket(connection_), events, 0};
        if (socket.fd < 0) {
            return true;  // nothing to wait on: the next libpq call says what is wrong
        }
        const int ready = ::poll(&socket, 1, static_cast<int>(std::min(left, kWaitHookEvery).count()));
        if (ready != 0) {
            return true;  // ready, hung up or failed: libpq reads which (EINTR: it waits again)
        }
        if (wait_hook_) {
            wait_hook_();
        }
    }
}

void PostgresConnection::give_up(const std::string& doing) {
    // The server may still be running it; the socket goes, and with it the transaction, so that the server
    // rolls back whatever it was doing once it runs again (or its own statement_timeout does).
    PQfinish(connection_);
    connection_ = nullptr;
    prepared_.clear();
    last_failure_ = FailureKind::kOther;
    throw StoreError(doing + ": the server did not answer within " +
                     std::to_string(deadlines_.reply.count()) +
                     " ms (the connection to the server is dropped, and made again before the next "
                     "statement)");
}

void PostgresConnection::flush_within(const std::string& doing) {
    for (;;) {
        const int pending = PQflush(connection_);
        if (pending <= 0) {
            return;  // all sent, or failed: the result says which
        }
        if (!wait_for_socket(POLLIN | POLLOUT, Clock::now() + deadlines_.reply)) {
            give_up(doing);
        }
        PQconsumeInput(connection_);  // the server may answer while we send; libpq must read it
    }
}

void PostgresConnection::await_result(const std::string& doing) {
    while (PQisBusy(connection_) != 0) {
        if (!wait_for_socket(POLLIN, Clock::now() + deadlines_.reply)) {
            give_up(doing);
        }
        if (PQconsumeInput(connection_) == 0) {
            return;  // the connection failed: PQgetResult says so
        }
    }
}

PGresult* PostgresConnection::round_trip(const std::function<int(PGconn*)>& send, const std::string& doing) {
    if (send(connection_) == 0) {
        return nullptr;
    }
    flush_within(doing);
    PGresult* kept = nullptr;
    for (;;) {
        await_result(doing);
        PGresult* next = PQgetResult(connection_);
        if (next == nullptr) {
            return kept;
        }
        const ExecStatusType status = PQresultStatus(next);
        if (status == PGRES_COPY_IN || status == PGRES_COPY_OUT || status == PGRES_COPY_BOTH) {
            PQclear(kept);
            return next;
        }
        if (kept != nullptr && !succeeded(kept)) {
            PQclear(next);  // the first failure is the one to tell
        } else {
            PQclear(kept);
            kept = next;
        }
    }
}

void PostgresConnection::put_copy(const std::function<int()>& put, const std::string& doing) {
    for (;;) {
        const int taken = put();
        if (taken != 0) {
            if (taken < 0) {
                throw StoreError(doing + ": " + trimmed(PQerrorMessage(connection_)));
            }
            return;
        }
        if (!wait_for_socket(POLLIN | POLLOUT, Clock::now() + deadlines_.reply)) {
            give_up(doing);
        }
        PQconsumeInput(connection_);
    }
}

void append_copy_text(std::string& line, std::string_view text) {
    for (const char c : text) {
        switch (c) {
            case '\\':
                line += "\\\\";
                break;
            case '\t':
                line += "\\t";
                break;
            case '\n':
                line += "\\n";
                break;
            case '\r':
                line += "\\r";
                break;
            default:
                line += c;
        }
    }
}

void PostgresConnection::copy_in(const std::string& target,
                                 const std::function<bool(std::string& block)>& next_block) {
    ensure_connected();
    const std::string doing = "copying into " + target.substr(0, target.find(' '));
    const std::string sql = "COPY " + target + " FROM STDIN";
    PGresult* started = round_trip([&](PGconn* server) { return PQsendQuery(server, sql.c_str()); }, doing);
    if (PQresultStatus(started) != PGRES_COPY_IN) {
        try {
            check(started, PGRES_COPY_IN, doing);  // throws, with the server's reason
        } catch (...) {
            PQclear(started);
            throw;
        }
    }
    PQclear(started);
    std::string block;
    bool more = true;
    while (more) {
        block.clear();
        more = next_block(block);
        if (!block.empty()) {
            put_copy([&] { return PQputCopyData(connection_, block.data(), static_cast<int>(block.size())); },
                     doing);
        }
    }
    put_copy([&] { return PQputCopyEnd(connection_, nullptr); }, doing);
    PGresult* finished = round_trip([](PGconn*) { return 1; }, doing);  // sent already: its result
    try {
        check(finished, PGRES_COMMAND_OK, doing);
    } catch (...) {
        PQclear(finished);
        throw;
    }
    PQclear(finished);
}

void PostgresConnection::check(PGresult* result, ExecStatusType expected, const std::string& doing) {
    if (result != nullptr && PQresultStatus(result) == expected) {
        last_failure_ = FailureKind::kNone;
        return;
    }
    const char* state = result != nullptr ? PQresultErrorField(result, PG_DIAG_SQLSTATE) : nullptr;
    const std::string code = state != nullptr ? state : "";
    last_failure_ = code == "23505"   ? FailureKind::kUniqueViolation
                    : code == "23503" ? FailureKind::kForeignKeyViolation
                                      : FailureKind::kOther;
    std::string reason = result != nullptr ? trimmed(PQresultErrorMessage(result)) : "";
    if (reason.empty() && connection_ != nullptr) {
        reason = trimmed(PQerrorMessage(connection_));
    }
    if (connection_ == nullptr || PQstatus(connection_) == CONNECTION_BAD) {
        reason += " (the connection to the server is lost)";
    }
    throw StoreError(doing + ": " + reason);
}

std::string PostgresConnection::prepared_name(const std::string& sql, const std::vector<Oid>& types) {
    std::string key = sql;
    for (const Oid type : types) {
        key += '\0' + std::to_string(type);
    }
    ensure_connected();
    if (const auto found = prepared_.find(key); found != prepared_.end()) {
        return found->second;
    }
    const std::string doing = "preparing '" + sql.substr(0, 60) + "'";
    std::string name;
    auto send = [&] {
        name = "talus_" + std::to_string(prepared_.size() + 1);
        return round_trip(
            [&](PGconn* server) {
                return PQsendPrepare(server, name.c_str(), sql.c_str(), static_cast<int>(types.size()),
                                     types.data());
            },
            doing);
    };
    PGresult* result = send();
    if (PQresultStatus(result) != PGRES_COMMAND_OK && worth_sending_again()) {
        PQclear(result);
        ensure_connected();  // a new session: no statement is prepared on it yet
        result = send();
    }
    try {
        check(result, PGRES_COMMAND_OK, doing);
    } catch (...) {
        PQclear(result);
        throw;
    }
    PQclear(result);
    prepared_.emplace(std::move(key), name);
    return name;
}

std::unique_ptr<PreparedStatement> PostgresConnection::prepare(std::string_view sql) {
    return std::make_unique<PostgresStatement>(*this, sql);
}

void PostgresConnection::execute(const std::string& sql) {
    const std::string doing = "running '" + sql.substr(0, 60) + "'";
    auto send = [&] {
        return round_trip([&](PGconn* server) { return PQsendQuery(server, sql.c_str()); }, doing);
    };
    ensure_connected();
    PGresult* result = send();
    if (!succeeded(result) && worth_sending_again()) {
        PQclear(result);
        ensure_connected();
        result = send();
    }
    const bool rows = result != nullptr && PQresultStatus(result) == PGRES_TUPLES_OK;  // SELECT pg_...()
    try {
        check(result, rows ? PGRES_TUPLES_OK : PGRES_COMMAND_OK, doing);
    } catch (...) {
        PQclear(result);
        throw;
    }
    PQclear(result);
}

void PostgresConnection::begin() {
    execute("BEGIN");
    in_transaction_ = true;
}

void PostgresConnection::commit() {
    try {
        execute("COMMIT");
    } catch (...) {
        in_transaction_ = false;
        throw;
    }
    in_transaction_ = false;
}

void PostgresConnection::rollback() noexcept {
    in_transaction_ = false;
    if (connection_ == nullptr || PQstatus(connection_) != CONNECTION_OK) {
        return;  // the transaction went with the connection
    }
    try {
        PQclear(round_trip([](PGconn* server) { return PQsendQuery(server, "ROLLBACK"); }, "rolling back"));
    } catch (const StoreError&) {
        // Dropped: the server rolls back a transaction whose connection is gone.
    }
}

void PostgresConnection::lock_audit_chain() {
    ensure_connected();
    const std::string sql = "SELECT pg_advisory_xact_lock(" + std::to_string(kAuditChainLockKey) + ")";
    PGresult* result = round_trip([&](PGconn* server) { return PQsendQuery(server, sql.c_str()); },
                                  "locking the audit trail");
    try {
        check(result, PGRES_TUPLES_OK, "locking the audit trail");
    } catch (...) {
        PQclear(result);
        throw;
    }
    PQclear(result);
}

}  // namespace talus::sessions::detail
