#pragma once
// The audit trail's chain: each entry's SHA-256 (libsodium's crypto_hash_sha256) over its canonical form,
// which holds the previous entry's hash, so that changing, removing or reordering an entry breaks every
// hash after it. The store keeps the entries and refuses UPDATE and DELETE; this file seals and checks.
//
// Canonical form (docs/accounts-and-audit.md), UTF-8 bytes, each field as its byte length in decimal, a
// colon, the bytes and a line feed; an absent field (no user, no patient) is the single line "-":
//   talus-audit-1\n  id  at  user  action  patient  detail  previous_hash
// e.g. "talus-audit-1\n1:1\n20:2026-12-17T14:00:00Z\n5:admin\n5:login\n-\n0:\n64:000...0\n".
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "talus/clinic/audit_anchor.hpp"
#include "talus/sessions/audit_entry.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::clinic {

std::string audit_canonical_form(const sessions::AuditEntry& entry);
/// Lowercase hex SHA-256 of the canonical form.
std::string audit_hash(const sessions::AuditEntry& entry);
/// An account's digest (sessions::AccountDigest): the lowercase hex SHA-256 of
///   talus-account-1\n  id  name  role  password_hash  disabled_at
/// in the canonical form's fields (a disabled_at of none is "-"). What decides who the account is and what it
/// may do; its failed logins are not in it (they change without an admin, at every wrong password).
std::string account_digest(const sessions::UserAccount& account);
/// From now on the store audits every change, seals every account change, and accepts record_audit
/// (sessions::AuditSeal); the accounts of a database from before version 12 are sealed as they are.
void seal_audit_trail(sessions::SessionStore& store);

struct AuditVerdict {
    std::int64_t entries = 0;
    /// The first entry whose hash, link or number does not fit; none when the chain is intact.
    std::optional<std::int64_t> first_broken_id;
    std::string reason;  // what does not fit there
    bool intact() const { return !first_broken_id; }
};

/// Checks the chain from the first entry to the last, then that every anchor's entry is still there with
/// its hash (audit_anchor.hpp). Without an anchor it cannot tell that entries were cut off the end: see
/// docs/accounts-and-audit.md.
AuditVerdict verify_audit_trail(const std::vector<sessions::AuditEntry>& entries,
                                const std::vector<AuditAnchor>& anchors = {});

}  // namespace talus::clinic
