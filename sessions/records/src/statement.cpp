#include "statement.hpp"

#include <type_traits>

#include "utf8_text.hpp"

namespace talus::sessions::detail {

Statement::Statement(Connection& db, std::string_view sql) : statement_(db.prepare(sql)) {}

Statement& Statement::bind(int index, std::int64_t value) {
    statement_->bind_integer(index, value);
    return *this;
}

Statement& Statement::bind(int index, double value) {
    statement_->bind_real(index, value);
    return *this;
}

Statement& Statement::bind(int index, std::string_view value) {
    statement_->bind_text(index, value);
    return *this;
}

Statement& Statement::bind_null(int index, ValueType type) {
    statement_->bind_null(index, type);
    return *this;
}

bool Statement::step() {
    return statement_->step();
}

std::int64_t Statement::run() {
    while (step()) {
    }
    const std::int64_t changed = statement_->changes();
    reset();
    return changed;
}

void Statement::reset() {
    statement_->reset();
}

bool Statement::is_null(int column) const {
    return statement_->is_null(column);
}
std::int64_t Statement::integer(int column) const {
    return statement_->integer(column);
}
double Statement::real(int column) const {
    return statement_->real(column);
}

std::string Statement::text(int column) const {
    return with_replacement_characters(raw_text(column));
}

bool Statement::text_was_repaired(int column) const {
    return !is_valid_utf8(raw_text(column));
}

std::string Statement::raw_text(int column) const {
    return statement_->raw_text(column);
}

std::optional<std::int64_t> Statement::optional_integer(int column) const {
    return is_null(column) ? std::nullopt : std::optional(integer(column));
}
std::optional<double> Statement::optional_real(int column) const {
    return is_null(column) ? std::nullopt : std::optional(real(column));
}
std::optional<std::string> Statement::optional_text(int column) const {
    return is_null(column) ? std::nullopt : std::optional(text(column));
}

void execute(Connection& db, const std::string& sql) {
    db.execute(sql);
}

Transaction::Transaction(Connection& db) : db_(db) {
    db_.begin();
}

Transaction::~Transaction() {
    if (!done_) {
        db_.rollback();
    }
}

void Transaction::commit() {
    db_.commit();
    done_ = true;
}

void Transaction::rollback() {
    if (!done_) {
        db_.rollback();
        done_ = true;
    }
}

}  // namespace talus::sessions::detail
