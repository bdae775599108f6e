#pragma once
// One login attempt as the store sees it: what the database holds about the name typed (the user, or none,
// and its failures in a row), and what the caller decided the attempt does. The rules (the delay, the
// password) are the caller's (clinic/accounts.hpp); the store makes reading the failures and writing the
// decision one atomic step (SessionStore::attempt_login), so that attempts made at once on several
// connections each see the ones before them.
#include <optional>
#include <string>

#include "talus/sessions/audit_entry.hpp"
#include "talus/sessions/user_account.hpp"

namespace talus::sessions {

/// What the database holds about a name typed at a login.
struct LoginState {
    /// None for a name no user has (regardless of case).
    std::optional<UserAccount> user;
    /// Failed logins in a row for the name and the time of the last (ISO 8601 UTC): the user's own count;
    /// for a name no user has, its login_failed entries in the audit trail (the only record of them), so
    /// that such a name is slowed down exactly as a user's is and a refusal does not tell which names exist.
    int failed_logins = 0;
    std::optional<std::string> last_failure_at;
};

/// What an attempt does, decided while the store holds the name's state.
struct LoginDecision {
    enum class Count {
        kLeave,    // refused before the password was judged, or a disabled account's right password
        kOneMore,  // a wrong password: one more failure, at the attempt's time
        kReset,    // a good login
    };
    Count count = Count::kLeave;
    /// A good login: the connection acts as the user from now on (and the audit entry names them).
    bool acts_as_user = false;
    /// Recorded when the connection audits.
    NewAuditEntry audit;
};

/// The audit detail of a failure for a name no user has, as attempt_login counts it: "unknown user 'NAME' at
/// TIME", TIME the attempt's (ISO 8601 UTC, as attempt_login's `at`).
std::string unknown_user_audit_detail(const std::string& name, const std::string& at);

}  // namespace talus::sessions
