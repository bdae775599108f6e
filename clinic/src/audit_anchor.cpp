#include "talus/clinic/audit_anchor.hpp"

#include <algorithm>
#include <charconv>

namespace talus::clinic {

namespace {

bool is_lower_hex(std::string_view text) {
    return std::all_of(text.begin(), text.end(),
                       [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

}  // namespace

std::optional<AuditAnchor> parse_audit_anchor(std::string_view text, std::string& why_not) {
    const std::size_t colon = text.find(':');
    if (colon == std::string_view::npos) {
        why_not = "an anchor is ID:HASH (as talus-cli audit head prints it), not '" + std::string(text) + "'";
        return std::nullopt;
    }
    const std::string_view id_text = text.substr(0, colon);
    const std::string_view hash = text.substr(colon + 1);
    AuditAnchor anchor;
    const auto [end, error] = std::from_chars(id_text.data(), id_text.data() + id_text.size(), anchor.id);
    if (error != std::errc() || end != id_text.data() + id_text.size() || anchor.id < 1) {
        why_not = "the anchor's entry number '" + std::string(id_text) + "' is not a whole number from 1";
        return std::nullopt;
    }
    if (hash.size() < kShortestAnchorHash || hash.size() > 64 || !is_lower_hex(hash)) {
        why_not = "the anchor's hash must be " + std::to_string(kShortestAnchorHash) +
                  " to 64 lowercase hex digits, not '" + std::string(hash) + "'";
        return std::nullopt;
    }
    anchor.hash = std::string(hash);
    why_not.clear();
    return anchor;
}

std::string audit_anchor_text(const AuditAnchor& anchor) {
    return std::to_string(anchor.id) + ":" + anchor.hash;
}

AuditAnchor audit_anchor_of(const sessions::AuditEntry& entry, std::size_t hash_digits) {
    return {entry.id, entry.hash.substr(0, std::min(hash_digits, entry.hash.size()))};
}

std::string anchor_problem(const std::vector<sessions::AuditEntry>& entries, const AuditAnchor& anchor) {
    const auto found = std::find_if(entries.begin(), entries.end(),
                                    [&](const sessions::AuditEntry& entry) { return entry.id == anchor.id; });
    if (found == entries.end()) {
        const std::string end =
            entries.empty() ? std::string("is empty") : "ends at entry " + std::to_string(entries.back().id);
        return "entry " + std::to_string(anchor.id) + " (anchored as " + audit_anchor_text(anchor) +
               ") is not in the trail, which " + end + ": entries were cut off its end";
    }
    if (!found->hash.starts_with(anchor.hash)) {
        // Entries cut off the end and then new ones appended (a login) look the same as a rewrite.
        return "its hash " + found->hash + " is not the anchored " + anchor.hash +
               ": the entries from here on were cut off or rewritten";
    }
    return {};
}

}  // namespace talus::clinic
