#include "account_seal.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include "schema.hpp"
#include "statement.hpp"
#include "talus/sessions/store_error.hpp"
#include "utf8_text.hpp"

namespace talus::sessions::detail {
namespace {

constexpr std::size_t kDigestLength = 64;

constexpr const char* kAccountColumns = "id, name, role, password_hash, disabled_at";

/// Raw bytes throughout: the digest is of the row as it is, never of how it is shown.
UserAccount account_from(const Statement& row) {
    UserAccount user;
    user.id = row.integer(0);
    user.name = row.raw_text(1);
    user.role = role_from_name(row.raw_text(2)).value_or(UserRole::kTherapist);
    user.password_hash = row.raw_text(3);
    if (!row.is_null(4)) {
        user.disabled_at = row.raw_text(4);
    }
    return user;
}

std::string who(const UserAccount& user) {
    return "user " + printable_quote(user.name) + " (id " + std::to_string(user.id) + ")";
}

std::string not_as_sealed(const UserAccount& user, std::int64_t entry_id) {
    return who(user) + " is not as the audit trail last recorded it (entry " + std::to_string(entry_id) +
           "): its name, role, password or access was changed outside talus";
}

std::string never_sealed(const UserAccount& user) {
    return who(user) + " has no account entry in the audit trail: it was added outside talus";
}

/// Lowercase, with every run of white space one space: how a trigger's SQL is compared.
std::string squeezed(const std::string& sql) {
    std::string out;
    for (const char c : sql) {
        if (std::isspace(static_cast<unsigned char>(c)) != 0) {
            if (!out.empty() && out.back() != ' ') {
                out += ' ';
            }
        } else {
            out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        }
    }
    return out;
}

std::vector<std::string> sqlite_guard_problems(Connection& db) {
    std::map<std::string, std::string> triggers;
    Statement select(db, "SELECT name, sql FROM sqlite_schema WHERE type = 'trigger' AND tbl_name = 'audit'");
    while (select.step()) {
        triggers[select.raw_text(0)] = squeezed(select.raw_text(1));
    }
    std::vector<std::string> problems;
    for (const char* change : {"update", "delete"}) {
        const std::string name = std::string("audit_refuses_") + change;
        const auto trigger = triggers.find(name);
        if (trigger == triggers.end()) {
            problems.push_back("the trigger " + name + " is missing: " + change +
                               "s of the audit trail are not refused (it was dropped outside talus)");
        } else if (trigger->second.find(std::string("before ") + change + " on audit") == std::string::npos ||
                   trigger->second.find("raise(abort") == std::string::npos) {
            problems.push_back("the trigger " + name + " does not refuse " + change +
                               "s of the audit trail (it was replaced outside talus)");
        }
    }
    return problems;
}

std::vector<std::string> postgres_guard_problems(Connection& db) {
    std::map<std::string, std::pair<std::string, std::string>> triggers;  // name: enabled, function's source
    Statement select(db,
                     "SELECT t.tgname, t.tgenabled::text, p.prosrc FROM pg_trigger t "
                     "JOIN pg_class c ON c.oid = t.tgrelid JOIN pg_proc p ON p.oid = t.tgfoid "
                     "WHERE c.relname = 'audit' AND NOT t.tgisinternal AND c.relnamespace = "
                     "(SELECT oid FROM pg_namespace WHERE nspname = current_schema())");
    while (select.step()) {
        triggers[select.raw_text(0)] = {select.raw_text(1), squeezed(select.raw_text(2))};
    }
    std::vector<std::string> problems;
    for (const char* change : {"update", "delete", "truncate"}) {
        const std::string name = std::string("audit_refuses_") + change;
        const auto trigger = triggers.find(name);
        if (trigger == triggers.end()) {
            problems.push_back("the trigger " + name + " is missing: " + change +
                               "s of the audit trail are not refused (it was dropped outside talus)");
        } else if (trigger->second.first == "D") {
            problems.push_back("the trigger " + name + " is disabled: " + change +
                               "s of the audit trail are not refused");
        } else if (trigger->second.second.find("raise exception") == std::string::npos) {
            problems.push_back("the trigger " + name + " does not refuse " + change +
                               "s of the audit trail (its function was replaced outside talus)");
        }
    }
    // A superuser passes every privilege: the triggers are the guard then. The program's own role must not
    // hold what migrations 6 and 12 revoked from it.
    struct Revoked {
        const char* table;
        const char* privilege;
    };
    constexpr Revoked kRevoked[] = {
        {"audit", "UPDATE"},   {"audit", "DELETE"},      {"audit", "TRUNCATE"},     {"users", "DELETE"},
        {"users", "TRUNCATE"}, {"talus_meta", "DELETE"}, {"talus_meta", "TRUNCATE"}};
    Statement role(db,
                   "SELECT CASE WHEN r.rolsuper THEN 1 ELSE 0 END, current_user::text FROM pg_roles r "
                   "WHERE r.rolname = current_user");
    if (!role.step() || role.integer(0) != 0) {
        return problems;
    }
    const std::string name = role.raw_text(1);
    Statement holds(db, "SELECT CASE WHEN has_table_privilege(?1, ?2) THEN 1 ELSE 0 END");
    for (const Revoked& revoked : kRevoked) {
        holds.bind(1, revoked.table).bind(2, revoked.privilege);
        const bool held = holds.step() && holds.integer(0) != 0;
        holds.reset();
        if (held) {
            problems.push_back("the role " + printable_quote(name) + " may " + revoked.privilege + " the " +
                               revoked.table + " table (talus revoked that; it was granted outside talus)");
        }
    }
    return problems;
}

}  // namespace

std::string account_seal_detail(const UserAccount& user, const std::string& digest) {
    return "user " + std::to_string(user.id) + ": " + digest + " (" + with_replacement_characters(user.name) +
           ", " + std::string(role_name(user.role)) + ", " +
           (user.disabled_at ? "disabled since " + *user.disabled_at : std::string("may log in")) + ")";
}

std::optional<AccountSeal> parse_account_seal(std::string_view detail) {
    constexpr std::string_view kStart = "user ";
    if (!detail.starts_with(kStart)) {
        return std::nullopt;
    }
    std::size_t at = kStart.size();
    std::int64_t id = 0;
    const std::size_t digits_from = at;
    while (at < detail.size() && at - digits_from < 18 &&
           std::isdigit(static_cast<unsigned char>(detail[at]))) {
        id = id * 10 + (detail[at] - '0');
        ++at;
    }
    if (at == digits_from || detail.substr(at, 2) != ": " || detail.size() < at + 2 + kDigestLength) {
        return std::nullopt;
    }
    const std::string_view digest = detail.substr(at + 2, kDigestLength);
    if (!std::all_of(digest.begin(), digest.end(), [](char c) {
            return std::isdigit(static_cast<unsigned char>(c)) != 0 || (c >= 'a' && c <= 'f');
        })) {
        return std::nullopt;
    }
    return AccountSeal{id, std::string(digest)};
}

std::vector<UserAccount> account_rows(Connection& db) {
    Statement select(db, std::string("SELECT ") + kAccountColumns + " FROM users ORDER BY id");
    std::vector<UserAccount> rows;
    while (select.step()) {
        rows.push_back(account_from(select));
    }
    return rows;
}

std::optional<UserAccount> account_row(Connection& db, std::int64_t user_id) {
    Statement select(db, std::string("SELECT ") + kAccountColumns + " FROM users WHERE id = ?1");
    select.bind(1, user_id);
    return select.step() ? std::optional(account_from(select)) : std::nullopt;
}

bool accounts_seal_pending(Connection& db) {
    Statement select(db, "SELECT value FROM talus_meta WHERE key = ?1");
    select.bind(1, std::string(kAccountsSealKey));
    return select.step() && select.raw_text(0) == kAccountsSealPending;
}

std::optional<std::string> accounts_deleted_problem(Connection& db) {
    Statement users(db, "SELECT count(*) FROM users");
    if (!users.step() || users.integer(0) > 0) {
        return std::nullopt;
    }
    Statement first(db,
                    "SELECT id, action FROM audit WHERE action IN ('user_added', 'account_sealed') "
                    "ORDER BY id LIMIT 1");
    if (!first.step()) {
        return std::nullopt;
    }
    return "the audit trail records accounts (entry " + std::to_string(first.integer(0)) + ", " +
           first.raw_text(1) +
           ") but the users table has none: they were deleted outside talus (a database that had accounts "
           "is never taken for one without them, which would ask for no login)";
}

std::vector<std::string> account_seal_problems(Connection& db, const AccountDigest& digest) {
    std::vector<std::string> problems;
    if (auto deleted = accounts_deleted_problem(db)) {
        problems.push_back(std::move(*deleted));
    }
    struct LastSeal {
        std::int64_t entry_id = 0;
        std::string digest;
    };
    std::map<std::int64_t, LastSeal> seals;
    {
        Statement select(db, "SELECT id, detail FROM audit WHERE action = ?1 ORDER BY id");
        select.bind(1, std::string(kAccountSealedAction));
        while (select.step()) {
            if (const auto seal = parse_account_seal(select.raw_text(1))) {
                seals[seal->user_id] = {select.integer(0), seal->digest};
            }
        }
    }
    const bool pending = accounts_seal_pending(db);
    const std::vector<UserAccount> users = account_rows(db);
    for (const UserAccount& user : users) {
        const auto seal = seals.find(user.id);
        if (seal == seals.end()) {
            if (!pending) {
                problems.push_back(never_sealed(user));
            }
        } else if (digest && digest(user) != seal->second.digest) {
            problems.push_back(not_as_sealed(user, seal->second.entry_id));
        }
    }
    for (const auto& [user_id, seal] : seals) {
        const bool there = std::any_of(users.begin(), users.end(),
                                       [id = user_id](const UserAccount& user) { return user.id == id; });
        if (!there) {
            problems.push_back(
                "user id " + std::to_string(user_id) + ", recorded at entry " +
                std::to_string(seal.entry_id) +
                ", is not in the users table: it was deleted outside talus (accounts are never "
                "deleted)");
        }
    }
    return problems;
}

std::optional<std::string> account_seal_problem(Connection& db, const AccountDigest& digest,
                                                const UserAccount& user) {
    const std::optional<UserAccount> row = account_row(db, user.id);
    if (!row) {
        return who(user) + " is not in the users table";
    }
    Statement last(
        db, "SELECT id, detail FROM audit WHERE action = ?1 AND detail LIKE ?2 ORDER BY id DESC LIMIT 1");
    last.bind(1, std::string(kAccountSealedAction)).bind(2, "user " + std::to_string(user.id) + ": %");
    if (!last.step()) {
        return accounts_seal_pending(db) ? std::nullopt : std::optional(never_sealed(*row));
    }
    const std::optional<AccountSeal> seal = parse_account_seal(last.raw_text(1));
    if (!seal || seal->user_id != user.id || digest(*row) != seal->digest) {
        return not_as_sealed(*row, last.integer(0));
    }
    return std::nullopt;
}

std::vector<std::string> audit_guard_problems(Connection& db) {
    return db.backend() == StoreBackend::kSqlite ? sqlite_guard_problems(db) : postgres_guard_problems(db);
}

}  // namespace talus::sessions::detail
