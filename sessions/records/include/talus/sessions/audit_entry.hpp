#pragma once
// One entry of the audit trail: who did what, when, to which patient's record. The store keeps entries in
// an append-only table (triggers refuse UPDATE and DELETE) and chains them: each holds the previous entry's
// hash and its own, computed by the seal the program gives the store (clinic/audit_trail.hpp has the
// canonical form and the check of the chain).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "talus/sessions/user_account.hpp"

namespace talus::sessions {

/// What the caller says; the store adds the time, the acting user and the chain.
struct NewAuditEntry {
    std::string action;  // "login", "patient_read", "run_finished", ... (docs/accounts-and-audit.md)
    std::optional<std::string> patient_code;
    std::string detail;
};

struct AuditEntry {
    std::int64_t id = 0;                   // consecutive from 1
    std::string at;                        // ISO 8601 UTC
    std::optional<std::string> user_name;  // none on a database without accounts, or before a login
    std::string action;
    std::optional<std::string> patient_code;
    std::string detail;
    std::string previous_hash;  // the previous entry's hash; 64 zeros for the first
    std::string hash;           // of this entry's canonical form, previous_hash included
};

/// Computes an entry's hash from every field but `hash` (lowercase hex).
using AuditEntryHash = std::function<std::string(const AuditEntry& unsealed)>;
/// A digest of what decides who an account is and what it may do: its id, name, role, password hash and
/// whether it may log in (lowercase hex). Each account change records it in the trail ("account_sealed"),
/// so that a row changed outside the program no longer matches what the trail last said of it.
using AccountDigest = std::function<std::string(const UserAccount& account)>;

/// What the program gives the store to keep the trail (clinic::seal_audit_trail). A seal without an
/// account digest audits, but cannot seal or check accounts: the store then refuses to change them.
struct AuditSeal {
    AuditSeal() = default;
    AuditSeal(AuditEntryHash entry, AccountDigest account = {})  // NOLINT: a hash alone is a seal
        : entry_hash(std::move(entry)), account_digest(std::move(account)) {}
    AuditEntryHash entry_hash;
    AccountDigest account_digest;
    explicit operator bool() const { return static_cast<bool>(entry_hash); }
};

/// Which entries audit_entries returns; an empty filter returns all.
struct AuditFilter {
    std::optional<std::string> patient_code;
    std::optional<std::string> user_name;
};

/// The previous hash of the first entry.
inline const std::string kAuditGenesisHash(64, '0');

}  // namespace talus::sessions
