// The store's half of a login attempt (talus/sessions/login_attempt.hpp): the name's failures read and the
// caller's decision written as one atomic step, so that parallel guesses get no more tries than the rule
// allows.
#include "talus/sessions/login_attempt.hpp"

#include "case_folding.hpp"
#include "connection.hpp"
#include "statement.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

constexpr std::string_view kUnknownUserPrefix = "unknown user '";
constexpr std::string_view kFailedAt = "' at ";
constexpr std::size_t kTimeLength = 20;  // "2026-12-17T10:00:00Z"

/// An unknown-user failure as recorded: the name, and the attempt's time when the detail says it.
struct RecordedFailure {
    std::string name;
    std::optional<std::string> at;
};

/// The failure an audit detail records; none for any other detail (a name too long to be a user's one).
std::optional<RecordedFailure> unknown_name_in(const std::string& detail) {
    if (!detail.starts_with(kUnknownUserPrefix)) {
        return std::nullopt;
    }
    const std::size_t timed = kUnknownUserPrefix.size() + kFailedAt.size() + kTimeLength;
    if (detail.size() >= timed &&
        detail.compare(detail.size() - kTimeLength - kFailedAt.size(), kFailedAt.size(), kFailedAt) == 0) {
        const std::size_t name_end = detail.size() - kTimeLength - kFailedAt.size();
        return RecordedFailure{detail.substr(kUnknownUserPrefix.size(), name_end - kUnknownUserPrefix.size()),
                               detail.substr(detail.size() - kTimeLength)};
    }
    // Before the attempt's time was recorded: the entry's own time.
    if (detail.size() > kUnknownUserPrefix.size() && detail.ends_with('\'')) {
        return RecordedFailure{
            detail.substr(kUnknownUserPrefix.size(), detail.size() - kUnknownUserPrefix.size() - 1),
            std::nullopt};
    }
    return std::nullopt;
}

}  // namespace

std::string unknown_user_audit_detail(const std::string& name, const std::string& at) {
    return std::string(kUnknownUserPrefix) + name + std::string(kFailedAt) + at;
}

void SessionStore::count_unknown_name_failures(const std::string& name, LoginState& state) const {
    // Every failure for the name, regardless of case, since a name no user has never logged in. Read
    // whole: the trail has no index on its details, and a clinic's failed logins are few.
    detail::Statement select(*db_,
                             "SELECT detail, at FROM audit WHERE action = 'login_failed' AND "
                             "detail LIKE 'unknown user %' ORDER BY id");
    const std::string key = detail::fold_case(name);
    while (select.step()) {
        const std::optional<RecordedFailure> recorded = unknown_name_in(select.raw_text(0));
        if (recorded && detail::fold_case(recorded->name) == key) {
            ++state.failed_logins;
            state.last_failure_at = recorded->at.value_or(select.raw_text(1));
        }
    }
}

LoginState SessionStore::login_state(const std::string& name) const {
    LoginState state;
    state.user = user_by_name(name);
    if (state.user) {
        state.failed_logins = state.user->failed_logins;
        state.last_failure_at = state.user->last_failure_at;
    } else {
        count_unknown_name_failures(name, state);
    }
    return state;
}

LoginState SessionStore::attempt_login(const std::string& name, const std::string& at,
                                       const std::function<LoginDecision(const LoginState&)>& decide) {
    detail::Transaction transaction(*db_);
    // Every login takes it, whether or not the name is a user's: the failures of a name no user has are
    // in the trail, which this same lock keeps in one order.
    db_->lock_audit_chain();
    const LoginState state = login_state(name);
    const LoginDecision decision = decide(state);
    if (state.user && decision.count != LoginDecision::Count::kLeave) {
        const bool failed = decision.count == LoginDecision::Count::kOneMore;
        detail::Statement update(*db_, failed ? "UPDATE users SET failed_logins = failed_logins + 1, "
                                                "last_failure_at = ?2 WHERE id = ?1"
                                              : "UPDATE users SET failed_logins = 0, last_failure_at = NULL "
                                                "WHERE id = ?1");
        update.bind(1, state.user->id);
        if (failed) {
            update.bind(2, at);
        }
        update.run();
    }
    const std::optional<UserAccount> acting_before = acting_user_;
    if (decision.acts_as_user && state.user) {
        acting_user_ = state.user;  // before the entry, which names who logged in
    }
    try {
        audit_change(decision.audit);
        transaction.commit();
    } catch (...) {
        acting_user_ = acting_before;
        throw;
    }
    return state;
}

}  // namespace talus::sessions
