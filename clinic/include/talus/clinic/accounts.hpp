#pragma once
// Clinician accounts over the store: who may add whom, logins and their slowdown after failures. Plain C++
// over sessions::SessionStore, so that another store can follow (docs/accounts-and-audit.md).
//
// Rules:
// - The first user of a database is its admin; adding anyone else, or changing another user's password,
//   takes an admin. A therapist may change their own password.
// - An admin changes another user's role and disables or enables their account (never their own: another
//   admin does that, so that nobody is left logged in with rights the database no longer gives them). The
//   store refuses a change that leaves no admin who may log in. A disabled account cannot log in, even
//   with its right password; what it made keeps its name.
// - Who asks is judged as the database has them now, not as they were at their login: an admin disabled
//   or made a therapist on another console can no longer manage users from this one.
// - A login with a wrong password changes nothing but the user's failure count (kept in the database, so
//   the slowdown holds across processes) and the audit trail. After kFreeLoginFailures failures in a row
//   each further attempt must wait login_delay(failures) after the last failure, or it is refused without
//   checking the password; a good login resets the count.
#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "talus/sessions/session_store.hpp"
#include "talus/sessions/user_account.hpp"

namespace talus::clinic {

/// A refused account action (not an admin, first user not an admin, a bad password, a refused login);
/// the message says what is wrong and that nothing was changed.
class AccountError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

using WallClock = std::chrono::system_clock;

inline constexpr int kFreeLoginFailures = 3;
inline constexpr std::chrono::seconds kFirstLoginDelay{5};
inline constexpr std::chrono::seconds kLongestLoginDelay{300};

/// How long after the last failure the next attempt must wait: none for the first kFreeLoginFailures
/// failures, then kFirstLoginDelay doubling with each further failure, capped at kLongestLoginDelay.
std::chrono::seconds login_delay(int failed_logins);

class Accounts {
  public:
    /// `store` must outlive this and should be sealed (seal_audit_trail) so that logins are audited.
    explicit Accounts(sessions::SessionStore& store) : store_(store) {}

    /// Whether logins are needed: the database has at least one user.
    bool required() const { return store_.user_count() > 0; }

    /// Adds a user; `by` is who asks (none only for the first user, who must be an admin).
    sessions::UserAccount add_user(const std::string& name, sessions::UserRole role,
                                   std::string_view password, const std::optional<sessions::UserAccount>& by);
    /// The user, once the password is right and no wait after failures is due; the store then acts as
    /// them. Throws AccountError saying why not (and how long to wait).
    sessions::UserAccount log_in(const std::string& name, std::string_view password,
                                 WallClock::time_point now = WallClock::now());
    void change_password(const std::string& name, std::string_view new_password,
                         const sessions::UserAccount& by);
    /// The user as changed. Throws AccountError saying why not, changing nothing.
    sessions::UserAccount change_role(const std::string& name, sessions::UserRole role,
                                      const sessions::UserAccount& by);
    sessions::UserAccount set_may_log_in(const std::string& name, bool may_log_in,
                                         const sessions::UserAccount& by);

  private:
    /// `by` as the database has them now; AccountError unless they are an admin who may log in.
    sessions::UserAccount admin_now(const sessions::UserAccount& by, const std::string& what) const;
    /// The user named, for an admin's change to someone else's account.
    sessions::UserAccount other_user(const std::string& name, const sessions::UserAccount& admin) const;

    sessions::SessionStore& store_;
};

/// "2026-12-17T14:00:00Z" for a time point, to the second.
std::string iso8601_utc(WallClock::time_point time);
/// The time of an ISO 8601 UTC text as this program writes it; none for any other text.
std::optional<WallClock::time_point> parse_iso8601_utc(const std::string& text);

}  // namespace talus::clinic
