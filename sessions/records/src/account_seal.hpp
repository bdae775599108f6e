#pragma once
// Internal: the accounts sealed into the audit trail, and the trail's append-only guard, checked from a
// connection (the store's, or talus-cli db check's read-only one).
//
// Every account change (added, password, role, disabled or enabled) appends, in its own transaction, an
// "account_sealed" entry after the change's own: "user 7: <digest> (ben, therapist, may log in)", the digest
// of the row as the change left it (AccountDigest). A user row whose digest is not the one the trail last
// recorded for it was changed outside the program (a role edited, a password hash copied from another
// user); a row with no such entry was added outside it; an entry whose user is gone names a row deleted.
// A database whose trail shows accounts but whose users table is empty is refused: it never passes for a
// database that never had accounts, which asks for no login.
//
// Accounts a database had before version 12 are sealed as they are by the first connection with a seal
// (talus_meta's accounts_seal is "pending" until then): what was done to them before is beyond this check.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "connection.hpp"
#include "talus/sessions/audit_entry.hpp"
#include "talus/sessions/user_account.hpp"

namespace talus::sessions::detail {

inline constexpr std::string_view kAccountSealedAction = "account_sealed";

/// The entry's detail for `user` as it is now, `digest` being its AccountDigest.
std::string account_seal_detail(const UserAccount& user, const std::string& digest);

/// The user and digest an account_sealed entry's detail names; none for any other text.
struct AccountSeal {
    std::int64_t user_id = 0;
    std::string digest;
};
std::optional<AccountSeal> parse_account_seal(std::string_view detail);

/// Every user row as the digest reads it (id, name, role, password hash, disabled_at), by id.
std::vector<UserAccount> account_rows(Connection& db);
/// One user's row, read the same way; none when there is no such id.
std::optional<UserAccount> account_row(Connection& db, std::int64_t user_id);

/// Whether the accounts still wait for their first seal (a database from before version 12).
bool accounts_seal_pending(Connection& db);

/// "the audit trail records accounts ... but the users table has none ...", when that is so.
std::optional<std::string> accounts_deleted_problem(Connection& db);

/// What is wrong with the accounts against the trail, each naming the user (see above); empty when every
/// row is as the trail last sealed it. Without a digest only the deleted accounts can be seen.
std::vector<std::string> account_seal_problems(Connection& db, const AccountDigest& digest);

/// The one user's problem against the trail's last seal of it, for a login.
std::optional<std::string> account_seal_problem(Connection& db, const AccountDigest& digest,
                                                const UserAccount& user);

/// What is missing of the audit table's append-only guard: its triggers (audit_refuses_update,
/// audit_refuses_delete, and on PostgreSQL audit_refuses_truncate, each enabled and raising), and on
/// PostgreSQL the revoked privileges of the program's role. Empty when whole.
std::vector<std::string> audit_guard_problems(Connection& db);

}  // namespace talus::sessions::detail
