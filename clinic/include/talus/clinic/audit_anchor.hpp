#pragma once
// An anchor: one entry of the audit trail (its number and hash) recorded outside the database, so that
// entries cut off the trail's end can be seen. The chain alone cannot show them: removing the newest entries
// leaves an intact, shorter chain. A clinic keeps the trail's end somewhere the database's editors cannot
// reach (`talus-cli audit head` into a log kept elsewhere, on paper, in a mail; every PDF report prints it)
// and gives it back to `talus-cli audit verify --anchor ID:HASH`: the entry must still be there, with that
// hash. Text form "ID:HASH"; a hash may be shortened to its first 16 hex digits (as the reports print it),
// which still takes 2^64 tries to match by chance.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "talus/sessions/audit_entry.hpp"

namespace talus::clinic {

struct AuditAnchor {
    std::int64_t id = 0;
    std::string hash;  // lowercase hex: all 64 digits, or at least the first kShortestAnchorHash
    bool operator==(const AuditAnchor&) const = default;
};

inline constexpr std::size_t kShortestAnchorHash = 16;

/// "ID:HASH" read back; none, with `why_not` saying what is wrong, for any other text.
std::optional<AuditAnchor> parse_audit_anchor(std::string_view text, std::string& why_not);
/// "ID:HASH" with the whole hash.
std::string audit_anchor_text(const AuditAnchor& anchor);
/// The entry as an anchor, its hash shortened to `hash_digits` (64: all of it).
AuditAnchor audit_anchor_of(const sessions::AuditEntry& entry, std::size_t hash_digits = 64);

/// What an anchor says of the trail: empty when its entry is there with its hash; otherwise why not (the
/// entry is gone and the trail ends before it, or its hash is another).
std::string anchor_problem(const std::vector<sessions::AuditEntry>& entries, const AuditAnchor& anchor);

}  // namespace talus::clinic
