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

/// An Argon2id hash, with hash_password's limits, of a random secret that was thrown away: what a name no
/// user has is checked against.
constexpr std::string_view kNobodysHash =
    "$argon2id$v=19$m=65536,t=2,p=1$NlqbfL+YVXB8KtReYcFaCg$AnJJ634UAHgqEloRjo5Ms8T/qkQ0WUoXNazjaS019qA";

/// UTF-8 characters (bytes that do not continue one); a byte that is not UTF-8 counts as one.
std::size_t character_count(std::string_view text) {
    return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char byte) {
        return (static_cast<unsigned char>(byte) & 0xc0) != 0x80;
    }));
}

/// The first kUserNameMaxCharacters characters of a name, cut where a character starts.
std::string at_most_a_user_name(const std::string& name) {
    std::size_t characters = 0;
    for (std::size_t i = 0; i < name.size(); ++i) {
        if ((static_cast<unsigned char>(name[i]) & 0xc0) != 0x80 &&
            characters++ == sessions::kUserNameMaxCharacters) {
            return name.substr(0, i);
        }
    }
    return name;
}

/// How long an attempt must still wait after the failures in a row it finds; zero when it may go on.
std::chrono::seconds wait_left(const sessions::LoginState& state, WallClock::time_point now) {
    const auto delay = login_delay(state.failed_logins);
    if (delay.count() == 0 || !state.last_failure_at) {
        return std::chrono::seconds{0};
    }
    const auto allowed_at = parse_iso8601_utc(*state.last_failure_at).value_or(now) + delay;
    return now < allowed_at ? std::chrono::ceil<std::chrono::seconds>(allowed_at - now)
                            : std::chrono::seconds{0};
}

/// The same words for every name, as it was typed: they tell nobody whether a user has it.
std::string wait_message(const std::string& name, const sessions::LoginState& state,
                         std::chrono::seconds wait) {
    return std::to_string(state.failed_logins) + " failed logins in a row for " + quoted(name) + ": wait " +
           std::to_string(wait.count()) +
           " s before trying again (the wait doubles with each further failure, up to " +
           std::to_string(kLongestLoginDelay.count()) +
           " s; a correct login resets it); the password was not checked";
}

std::string refused_detail(const std::string& name, const sessions::LoginState& state) {
    return quoted(state.user ? state.user->name : name) + " after " + std::to_string(state.failed_logins) +
           " failed logins";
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
    if (character_count(name) > sessions::kUserNameMaxCharacters) {
        // No user has such a name, so refusing it at once tells nothing; the trail keeps a bounded record.
        audit(store_, "login_failed",
              "unknown user " + quoted(at_most_a_user_name(name) + "...") + " (" +
                  std::to_string(name.size()) + " bytes)");
        throw AccountError("wrong user name or password (a user name has at most " +
                           std::to_string(sessions::kUserNameMaxCharacters) +
                           " characters); nothing was changed");
    }
    // A first look without the lock: during a wait the password is not checked, so that guesses hammered
    // at a slowed-down name cost no Argon2id each.
    const sessions::LoginState seen = store_.login_state(name);
    if (const auto wait = wait_left(seen, now); wait.count() > 0) {
        audit(store_, "login_refused", refused_detail(name, seen));
        throw AccountError(wait_message(name, seen, wait));
    }
    // The verdict outside the lock, since Argon2id is the slow part. A name no user has is checked against a
    // hash no password matches, which takes as long: its refusal does not tell that nobody has the name.
    const std::string hash_seen = seen.user ? seen.user->password_hash : std::string(kNobodysHash);
    const bool matches_seen = password_matches(hash_seen, password);

    // The verdict counts only through the atomic step: the delay is checked again against the failures as
    // they are then, after every attempt made meanwhile on any connection.
    enum class Outcome { kWaiting, kWrong, kDisabled, kSealBroken, kGood };
    std::string seal_problem;
    Outcome outcome = Outcome::kWrong;
    std::chrono::seconds wait{0};
    using Count = sessions::LoginDecision::Count;
    const sessions::LoginState held = store_.attempt_login(
        name, iso8601_utc(now), [&](const sessions::LoginState& state) -> sessions::LoginDecision {
            wait = wait_left(state, now);
            if (wait.count() > 0) {
                outcome = Outcome::kWaiting;  // its verdict is not used
                return {Count::kLeave, false, {"login_refused", std::nullopt, refused_detail(name, state)}};
            }
            const std::string hash = state.user ? state.user->password_hash : std::string(kNobodysHash);
            // A password changed meanwhile (rare) is checked again, under the lock.
            const bool matches = hash == hash_seen ? matches_seen : password_matches(hash, password);
            if (!matches || !state.user) {
                outcome = Outcome::kWrong;
                return {Count::kOneMore,
                        false,
                        {"login_failed", std::nullopt,
                         state.user ? quoted(state.user->name) + ": wrong password"
                                    : sessions::unknown_user_audit_detail(name, iso8601_utc(now))}};
            }
            if (!state.user->may_log_in()) {
                // Said only after the right password: a refusal for a wrong one does not tell who was
                // disabled. Its failure count is left as it is.
                outcome = Outcome::kDisabled;
                return {Count::kLeave,
                        false,
                        {"login_refused", std::nullopt, quoted(state.user->name) + ": account disabled"}};
            }
            if (const std::optional<std::string> changed = store_.account_seal_problem(*state.user)) {
                // The row is not what talus last made it (a role edited, a password hash copied in): whoever
                // logs in with it would act as someone the trail never said they were.
                outcome = Outcome::kSealBroken;
                seal_problem = *changed;
                return {Count::kLeave,
                        false,
                        {"login_refused", std::nullopt, quoted(state.user->name) + ": " + *changed}};
            }
            outcome = Outcome::kGood;
            return {Count::kReset,
                    true,
                    {"login", std::nullopt,
                     state.user->name + " (" + std::string(sessions::role_name(state.user->role)) + ")"}};
        });
    switch (outcome) {
        case Outcome::kWaiting:
            throw AccountError(wait_message(name, held, wait));
        case Outcome::kWrong:
            // The same words for an unknown name and a wrong password: a refusal does not tell which names
            // exist.
            throw AccountError("wrong user name or password; nothing was changed");
        case Outcome::kDisabled:
            throw AccountError("the account " + quoted(held.user->name) + " was disabled by an admin (" +
                               *held.user->disabled_at + "): ask an admin to enable it; nothing was changed");
        case Outcome::kSealBroken:
            throw AccountError(seal_problem +
                               "; the login is refused and nothing was changed: tell the clinic's admin "
                               "(talus-cli audit verify names every such account)");
        case Outcome::kGood:
            break;
    }
    return *held.user;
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
