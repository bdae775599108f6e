#include "talus/clinic/audit_trail.hpp"

#include <sodium.h>

#include <stdexcept>

namespace talus::clinic {
namespace {

void append_field(std::string& form, const std::optional<std::string>& field) {
    if (!field) {
        form += "-\n";
        return;
    }
    form += std::to_string(field->size()) + ":" + *field + "\n";
}

}  // namespace

std::string audit_canonical_form(const sessions::AuditEntry& entry) {
    std::string form = "talus-audit-1\n";
    append_field(form, std::to_string(entry.id));
    append_field(form, entry.at);
    append_field(form, entry.user_name);
    append_field(form, entry.action);
    append_field(form, entry.patient_code);
    append_field(form, entry.detail);
    append_field(form, entry.previous_hash);
    return form;
}

namespace {

std::string sha256_hex(const std::string& form) {
    if (sodium_init() < 0) {
        throw std::runtime_error("libsodium cannot start on this system: the audit trail cannot be sealed");
    }
    unsigned char digest[crypto_hash_sha256_BYTES];
    crypto_hash_sha256(digest, reinterpret_cast<const unsigned char*>(form.data()), form.size());
    char hex[2 * crypto_hash_sha256_BYTES + 1];
    sodium_bin2hex(hex, sizeof hex, digest, sizeof digest);
    return hex;
}

}  // namespace

std::string audit_hash(const sessions::AuditEntry& entry) {
    return sha256_hex(audit_canonical_form(entry));
}

std::string account_digest(const sessions::UserAccount& account) {
    std::string form = "talus-account-1\n";
    append_field(form, std::to_string(account.id));
    append_field(form, account.name);
    append_field(form, std::string(sessions::role_name(account.role)));
    append_field(form, account.password_hash);
    append_field(form, account.disabled_at);
    return sha256_hex(form);
}

void seal_audit_trail(sessions::SessionStore& store) {
    store.set_audit_seal(sessions::AuditSeal(&audit_hash, &account_digest));
}

AuditVerdict verify_audit_trail(const std::vector<sessions::AuditEntry>& entries,
                                const std::vector<AuditAnchor>& anchors) {
    AuditVerdict verdict;
    verdict.entries = static_cast<std::int64_t>(entries.size());
    std::string previous_hash = sessions::kAuditGenesisHash;
    std::int64_t expected_id = 1;
    for (const sessions::AuditEntry& entry : entries) {
        const auto broken = [&](std::string reason) {
            verdict.first_broken_id = entry.id;
            verdict.reason = std::move(reason);
            return verdict;
        };
        if (entry.id != expected_id) {
            return broken("its number follows " + std::to_string(expected_id - 1) +
                          " (entries between them are missing)");
        }
        if (entry.previous_hash != previous_hash) {
            return broken("it does not hold the hash of the entry before it");
        }
        if (audit_hash(entry) != entry.hash) {
            return broken("its hash does not match its content (it was changed after it was written)");
        }
        previous_hash = entry.hash;
        ++expected_id;
    }
    // An intact chain, as long as it should be: each anchor names an entry that must still be in it.
    for (const AuditAnchor& anchor : anchors) {
        if (std::string problem = anchor_problem(entries, anchor); !problem.empty()) {
            verdict.first_broken_id = anchor.id;
            verdict.reason = std::move(problem);
            return verdict;
        }
    }
    return verdict;
}

}  // namespace talus::clinic
