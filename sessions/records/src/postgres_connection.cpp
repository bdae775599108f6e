#include "postgres_connection.hpp"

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
        auto send = [&] {
            const std::string name = connection_.prepared_name(sql_, types_);
            return PQexecPrepared(connection_.handle(), name.c_str(), static_cast<int>(pointers.size()),
                                  pointers.data(), nullptr, nullptr, 0);
        };
        result_ = send();
        if (!succeeded(result_) && connection_.worth_sending_again()) {
            PQclear(result_);
            result_ = nullptr;
            result_ = send();  // prepared_name reconnects first
        }
        const ExecStatusType status = PQresultStatus(result_);
        try {
            connection_.check(result_, status == PGRES_TUPLES_OK ? PGRES_TUPLES_OK : PGRES_COMMAND_OK,
                              "running '" + sql_.substr(0, 60) + "'");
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

PostgresConnection::PostgresConnection(const std::string& uri, const std::string& shown) : shown_(shown) {
    // A server that does not answer is given up on after 10 s (libpq waits for TCP's own timeout otherwise),
    // unless the URI says otherwise: its parameters come after, and win.
    const char* keywords[] = {"connect_timeout", "dbname", nullptr};
    const char* values[] = {"10", uri.c_str(), nullptr};
    connection_ = PQconnectdbParams(keywords, values, 1);
    if (connection_ == nullptr || PQstatus(connection_) != CONNECTION_OK) {
        const std::string reason =
            connection_ != nullptr ? trimmed(PQerrorMessage(connection_)) : std::string("out of memory");
        PQfinish(connection_);
        connection_ = nullptr;
        throw StoreError(shown + ": cannot connect: " + reason);
    }
    if (PQsetClientEncoding(connection_, "UTF8") != 0) {
        PQfinish(connection_);
        connection_ = nullptr;
        throw StoreError(shown + ": the server cannot talk UTF-8");
    }
    // Notices (NOTICE: relation exists...) are the server's, not the user's.
    PQsetNoticeProcessor(
        connection_, [](void*, const char*) {}, nullptr);
}

PostgresConnection::~PostgresConnection() {
    PQfinish(connection_);
}

void PostgresConnection::ensure_connected() {
    if (PQstatus(connection_) == CONNECTION_OK) {
        return;
    }
    if (in_transaction_) {
        throw StoreError(
            shown_ + ": the connection to the server was lost inside a transaction; nothing of it was kept");
    }
    PQreset(connection_);
    prepared_.clear();  // they went with the server's session
    if (PQstatus(connection_) != CONNECTION_OK) {
        throw StoreError(shown_ + ": the server cannot be reached: " + trimmed(PQerrorMessage(connection_)));
    }
    PQsetClientEncoding(connection_, "UTF8");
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
    PGresult* started = PQexec(connection_, ("COPY " + target + " FROM STDIN").c_str());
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
        if (!block.empty() && PQputCopyData(connection_, block.data(), static_cast<int>(block.size())) != 1) {
            PQputCopyEnd(connection_, "talus: the copy stopped");
            throw StoreError(doing + ": " + PQerrorMessage(connection_));
        }
    }
    if (PQputCopyEnd(connection_, nullptr) != 1) {
        throw StoreError(doing + ": " + PQerrorMessage(connection_));
    }
    PGresult* finished = PQgetResult(connection_);
    const auto clear_the_rest = [this] {
        while (PGresult* rest = PQgetResult(connection_)) {
            PQclear(rest);
        }
    };
    try {
        check(finished, PGRES_COMMAND_OK, doing);
    } catch (...) {
        PQclear(finished);
        clear_the_rest();
        throw;
    }
    PQclear(finished);
    clear_the_rest();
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
    if (reason.empty()) {
        reason = trimmed(PQerrorMessage(connection_));
    }
    if (PQstatus(connection_) == CONNECTION_BAD) {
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
    std::string name = "talus_" + std::to_string(prepared_.size() + 1);
    PGresult* result =
        PQprepare(connection_, name.c_str(), sql.c_str(), static_cast<int>(types.size()), types.data());
    if (PQresultStatus(result) != PGRES_COMMAND_OK && worth_sending_again()) {
        PQclear(result);
        ensure_connected();  // a new session: no statement is prepared on it yet
        name = "talus_" + std::to_string(prepared_.size() + 1);
        result =
            PQprepare(connection_, name.c_str(), sql.c_str(), static_cast<int>(types.size()), types.data());
    }
    try {
        check(result, PGRES_COMMAND_OK, "preparing '" + sql.substr(0, 60) + "'");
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
    ensure_connected();
    PGresult* result = PQexec(connection_, sql.c_str());
    if (!succeeded(result) && worth_sending_again()) {
        PQclear(result);
        ensure_connected();
        result = PQexec(connection_, sql.c_str());
    }
    const bool rows = result != nullptr && PQresultStatus(result) == PGRES_TUPLES_OK;  // SELECT pg_...()
    try {
        check(result, rows ? PGRES_TUPLES_OK : PGRES_COMMAND_OK, "running '" + sql.substr(0, 60) + "'");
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
    if (PQstatus(connection_) == CONNECTION_OK) {
        PQclear(PQexec(connection_, "ROLLBACK"));
    }
}

void PostgresConnection::lock_audit_chain() {
    ensure_connected();
    PGresult* result = PQexec(
        connection_, ("SELECT pg_advisory_xact_lock(" + std::to_string(kAuditChainLockKey) + ")").c_str());
    try {
        check(result, PGRES_TUPLES_OK, "locking the audit trail");
    } catch (...) {
        PQclear(result);
        throw;
    }
    PQclear(result);
}

}  // namespace talus::sessions::detail
