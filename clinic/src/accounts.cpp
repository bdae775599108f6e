#include "talus/clinic/accounts.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>

#include "talus/clinic/password_hash.hpp"

namespace talus::clinic {
namespace {

using sessions::UserAccount;
using sessions::UserRole;

void audit(sessions::SessionStore& store, std::string action, std::string detail) {
    if (store.audits()) {
        store.record_audit({std::move(action), std::nullopt, std::move(detail)});
    }
}

void check_new_password(std::string_view password) {
    if (const std::string problem = password_problem(password); !problem.empty()) {
        throw AccountError(problem + "; nothing was changed");
    }
}

std::string quoted(const std::string& name) {
    return "'" + name + "'";
}

}  // namespace

std::chrono::seconds login_delay(int failed_logins) {
    if (failed_logins < kFreeLoginFailures) {
        return std::chrono::seconds{0};
    }
    // Doubling from the first delay; the shift is bounded so that it cannot overflow.
    const int doublings = std::min(failed_logins - kFreeLoginFailures, 16);
    const std::chrono::seconds doubled{kFirstLoginDelay.count() << doublings};
    return std::min(doubled, kLongestLoginDelay);
}

std::string iso8601_utc(WallClock::time_point time) {
    const std::time_t seconds = WallClock::to_time_t(time);
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

std::optional<WallClock::time_point> parse_iso8601_utc(const std::string& text) {
    std::tm utc{};
    char zone = 0;
    int consumed = 0;
    if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c%n", &utc.tm_year, &utc.tm_mon, &utc.tm_mday,
                    &utc.tm_hour, &utc.tm_min, &utc.tm_sec, &zone, &consumed) != 7 ||
        zone != 'Z' || static_cast<std::size_t>(consumed) != text.size()) {
        return std::nullopt;
    }
    utc.tm_year -= 1900;
    utc.tm_mon -= 1;
    return WallClock::from_time_t(timegm(&utc));
}

UserAccount Accounts::add_user(const std::string& name, UserRole role, std::string_view password,
                               const std::optional<UserAccount>& by) {
    const bool first = store_.user_count() == 0;
    if (first && role != UserRole::kAdmin) {
        throw AccountError("the first user of a database is its admin: add " + quoted(name) +
                           " with role admin (therapists come after); nothing was changed");
    }
    if (!first) {
        if (!by) {
            throw AccountError("only an admin may add users; nothing was changed");
        }
        admin_now(*by, "add users");
    }
    check_new_password(password);
    return store_.add_user({name, role, hash_password(password)});
}

UserAccount Accounts::log_in(const std::string& name, std::string_view password, WallClock::time_point now) {
    // The same words for an unknown name and a wrong password: a refusal does not tell which names exist.
    const std::string wrong = "wrong user name or password; nothing was changed";
    const std::optional<UserAccount> user = store_.user_by_name(name);
    if (!user) {
        audit(store_, "login_failed", "unknown user " + quoted(name));
        throw AccountError(wrong);
    }
    const auto delay = login_delay(user->failed_logins);
    if (delay.count() > 0 && user->last_failure_at) {
        const auto last_failure = parse_iso8601_utc(*user->last_failure_at);
        const auto allowed_at = last_failure.value_or(now) + delay;
        if (now < allowed_at) {
            const auto wait_s = std::chrono::ceil<std::chrono::seconds>(allowed_at - now).count();
            audit(store_, "login_refused",
                  quoted(user->name) + " after " + std::to_string(user->failed_logins) + " failed logins");
            throw AccountError(std::to_string(user->failed_logins) + " failed logins in a row for " +
                               quoted(user->name) + ": wait " + std::to_string(wait_s) +
                               " s before trying again (the wait doubles with each further failure, up to " +
                               std::to_string(kLongestLoginDelay.count()) +
                               " s; a correct login resets it); the password was not checked");
        }
    }
    if (!password_matches(user->password_hash, password)) {
        store_.record_failed_login(user->id, iso8601_utc(now));
        audit(store_, "login_failed", quoted(user->name) + ": wrong password");
        throw AccountError(wrong);
    }
    if (!user->may_log_in()) {
        // Said only after the right password: a refusal for a wrong one does not tell who was disabled.
        audit(store_, "login_refused", quoted(user->name) + ": account disabled");
        throw AccountError("the account " + quoted(user->name) + " was disabled by an admin (" +
                           *user->disabled_at + "): ask an admin to enable it; nothing was changed");
    }
    if (const std::optional<std::string> changed = store_.account_seal_problem(*user)) {
        // The row is not what talus last made it (a role edited, a password hash copied in): whoever logs
        // in with it would act as someone the trail never said they were.
        audit(store_, "login_refused", quoted(user->name) + ": " + *changed);
        throw AccountError(*changed +
                           "; the login is refused and nothing was changed: tell the clinic's admin "
                           "(talus-cli audit verify names every such account)");
    }
    store_.clear_failed_logins(user->id);
    store_.set_acting_user(user);
    audit(store_, "login", user->name + " (" + std::string(sessions::role_name(user->role)) + ")");
    return *user;
}

void Accounts::change_password(const std::string& name, std::string_view new_password,
                               const UserAccount& by) {
    const std::optional<UserAccount> user = store_.user_by_name(name);
    if (!user) {
        throw AccountError("no user named " + quoted(name) + "; nothing was changed");
    }
    if (user->id != by.id) {
        admin_now(by, "change another user's password");
    }
    check_new_password(new_password);
    store_.set_password_hash(user->id, hash_password(new_password));
}

UserAccount Accounts::admin_now(const UserAccount& by, const std::string& what) const {
    const std::optional<UserAccount> now = store_.user_by_name(by.name);
    std::string why_not;
    if (!now || now->id != by.id) {
        why_not = quoted(by.name) + " is not a user any more";
    } else if (!now->may_log_in()) {
        why_not = quoted(by.name) + "'s account is disabled";
    } else if (now->role != UserRole::kAdmin) {
        why_not = quoted(by.name) + " is a therapist";
    } else {
        return *now;
    }
    throw AccountError("only an admin may " + what + " (" + why_not + "); nothing was changed");
}

UserAccount Accounts::other_user(const std::string& name, const UserAccount& admin) const {
    const std::optional<UserAccount> user = store_.user_by_name(name);
    if (!user) {
        throw AccountError("no user named " + quoted(name) + "; nothing was changed");
    }
    if (user->id == admin.id) {
        throw AccountError("an admin's own role and account are changed by another admin (" +
                           quoted(admin.name) +
                           " would otherwise stay logged in with rights the database no longer gives); "
                           "nothing was changed");
    }
    return *user;
}

UserAccount Accounts::change_role(const std::string& name, UserRole role, const UserAccount& by) {
    const UserAccount user = other_user(name, admin_now(by, "change a user's role"));
    store_.set_user_role(user.id, role);  // the store keeps an admin who may log in
    return *store_.user_by_name(name);
}

UserAccount Accounts::set_may_log_in(const std::string& name, bool may_log_in, const UserAccount& by) {
    const UserAccount user =
        other_user(name, admin_now(by, may_log_in ? "enable an account" : "disable an account"));
    store_.set_user_disabled(user.id, !may_log_in);  // the store keeps an admin who may log in
    return *store_.user_by_name(name);
}

}  // namespace talus::clinic
