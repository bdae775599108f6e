#pragma once
// A clinician's account as the store keeps it: a name unique regardless of case (as patient codes are), a
// role, the password's Argon2id hash (never the password) and the count of failed logins since the last
// good one, and whether an admin disabled it (an account is never deleted: the records name who made
// them). What the roles may do, how the hash is made and how failures slow logins down live above the
// store (clinic/accounts.hpp); docs/accounts-and-audit.md says why.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace talus::sessions {

/// An admin also manages users (and, in the console, device profiles and safety limits).
enum class UserRole { kTherapist, kAdmin };

/// "therapist" or "admin", as stored and as typed on the command line.
std::string_view role_name(UserRole role);
std::optional<UserRole> role_from_name(std::string_view name);

/// What add_user needs.
struct NewUserAccount {
    std::string name;
    UserRole role = UserRole::kTherapist;
    std::string password_hash;  // crypto_pwhash_str's text: algorithm, limits, salt and hash
};

struct UserAccount {
    std::int64_t id = 0;
    std::string name;
    UserRole role = UserRole::kTherapist;
    std::string password_hash;
    std::string created_at;  // ISO 8601 UTC
    int failed_logins = 0;   // since the last successful login
    std::optional<std::string> last_failure_at;
    /// When an admin disabled the account (ISO 8601 UTC); none while it may log in.
    std::optional<std::string> disabled_at;

    bool may_log_in() const { return !disabled_at; }
};

/// Longest user name, in characters.
inline constexpr std::size_t kUserNameMaxCharacters = 64;

}  // namespace talus::sessions
