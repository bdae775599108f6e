#pragma once
// Internal: a prepared statement with bound parameters on either backend (connection.hpp), released on
// destruction, and the transaction that rolls back unless committed.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "connection.hpp"

namespace talus::sessions::detail {

class Statement {
  public:
    Statement(Connection& db, std::string_view sql);
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    // Parameters are 1-based, as in SQLite (?1 is $1 on PostgreSQL).
    Statement& bind(int index, std::int64_t value);
    Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
    Statement& bind(int index, double value);
    Statement& bind(int index, std::string_view value);
    Statement& bind(int index, const std::string& value) { return bind(index, std::string_view(value)); }
    Statement& bind(int index, const char* value) { return bind(index, std::string_view(value)); }
    Statement& bind_null(int index, ValueType type = ValueType::kText);
    template <typename T>
    Statement& bind(int index, const std::optional<T>& value) {
        return value ? bind(index, *value) : bind_null(index, type_of<T>());
    }

    /// True while there is a row to read.
    bool step();
    /// Runs a statement that returns no rows; the number of rows it changed.
    std::int64_t run();
    void reset();

    // Columns are 0-based, as in SQLite.
    bool is_null(int column) const;
    std::int64_t integer(int column) const;
    double real(int column) const;
    /// The text as UTF-8: bytes that are not (a row written by an older talus) become U+FFFD, so that no
    /// reader, JSON export or screen ever meets them.
    std::string text(int column) const;
    /// True when text(column) had to replace something.
    bool text_was_repaired(int column) const;
    /// The bytes as stored.
    std::string raw_text(int column) const;
    std::optional<std::int64_t> optional_integer(int column) const;
    std::optional<double> optional_real(int column) const;
    std::optional<std::string> optional_text(int column) const;

  private:
    template <typename T>
    static constexpr ValueType type_of() {
        if constexpr (std::is_floating_point_v<T>) {
            return ValueType::kReal;
        } else if constexpr (std::is_integral_v<T>) {
            return ValueType::kInteger;
        } else {
            return ValueType::kText;
        }
    }
    std::unique_ptr<PreparedStatement> statement_;
};

/// Runs SQL without parameters (schema and pragmas); throws StoreError with the database's message.
void execute(Connection& db, const std::string& sql);

/// A write transaction (Connection::begin), rolled back when not committed (an exception left the scope).
class Transaction {
  public:
    explicit Transaction(Connection& db);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();
    /// Ends it now, changing nothing: on PostgreSQL a failed statement spoils the rest of its transaction,
    /// so a message that needs another query asks it after this.
    void rollback();

  private:
    Connection& db_;
    bool done_ = false;
};

}  // namespace talus::sessions::detail
