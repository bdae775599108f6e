// The store's checks of itself that a file-writing user could otherwise defeat unseen: the accounts against
// the audit trail, the trail's append-only guard, and the database's own id (account_seal.hpp,
// docs/accounts-and-audit.md).
#include "account_seal.hpp"
#include "run_recovery_file.hpp"
#include "schema.hpp"
#include "statement.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {

using detail::Statement;

void SessionStore::check_opened() {
    {
        Statement id(*db_, "SELECT value FROM talus_meta WHERE key = ?1");
        id.bind(1, std::string(detail::kDatabaseIdKey));
        if (!id.step()) {
            throw StoreError(
                "has no database id (talus_meta, made by schema version 12): it was changed "
                "outside talus; nothing was changed");
        }
        database_id_ = id.raw_text(0);
    }
    detail::note_database_id(location_, database_id_);
    if (const auto deleted = detail::accounts_deleted_problem(*db_)) {
        throw StoreError(*deleted +
                         "; nothing was changed. Restore the database from a backup, and tell the "
                         "clinic's admin");
    }
}

std::vector<std::string> SessionStore::audit_guard_problems() const {
    return detail::audit_guard_problems(*db_);
}

std::vector<std::string> SessionStore::account_seal_problems() const {
    return detail::account_seal_problems(*db_, seal_.account_digest);
}

std::optional<std::string> SessionStore::account_seal_problem(const UserAccount& user) const {
    if (!seal_.account_digest) {
        return std::nullopt;
    }
    return detail::account_seal_problem(*db_, seal_.account_digest, user);
}

void SessionStore::require_account_digest() const {
    if (!seal_ || !seal_.account_digest) {
        throw StoreError(
            "this connection does not keep the audit trail's account entries (no seal with an account "
            "digest: "
            "clinic::seal_audit_trail): accounts are changed only with them; nothing was changed");
    }
}

void SessionStore::seal_account(std::int64_t user_id) {
    const std::optional<UserAccount> row = detail::account_row(*db_, user_id);
    if (!row) {
        throw StoreError("no user with id " + std::to_string(user_id) + "; nothing was changed");
    }
    append_audit_entry({std::string(detail::kAccountSealedAction), std::nullopt,
                        detail::account_seal_detail(*row, seal_.account_digest(*row))});
}

void SessionStore::seal_pending_accounts() {
    if (!seal_ || !seal_.account_digest || !detail::accounts_seal_pending(*db_)) {
        return;
    }
    detail::Transaction transaction(*db_);
    db_->lock_audit_chain();
    // Read again under the lock: another console may have sealed them meanwhile.
    if (!detail::accounts_seal_pending(*db_)) {
        return;
    }
    for (const UserAccount& row : detail::account_rows(*db_)) {
        append_audit_entry({std::string(detail::kAccountSealedAction), std::nullopt,
                            detail::account_seal_detail(row, seal_.account_digest(row)) +
                                ", as found when accounts were first sealed (schema version 12)"});
    }
    Statement done(*db_, "UPDATE talus_meta SET value = ?2 WHERE key = ?1");
    done.bind(1, std::string(detail::kAccountsSealKey)).bind(2, std::string(detail::kAccountsSealDone));
    done.run();
    transaction.commit();
}

}  // namespace talus::sessions
