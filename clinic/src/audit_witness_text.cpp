#include "talus/clinic/audit_witness_text.hpp"

#include <algorithm>

namespace talus::clinic {
namespace {

constexpr std::size_t kLongestSeenAt = 32;

bool is_seen_at(const std::string& text) {
    return !text.empty() && text.size() <= kLongestSeenAt &&
           std::all_of(text.begin(), text.end(), [](char c) { return c > ' ' && c < 0x7f; });
}

/// One line's anchor, or why it is not one.
std::optional<WitnessedAnchor> parse_line(const std::string& line, std::string& why_not) {
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) {
        why_not = "not an anchor and the time it was seen";
        return std::nullopt;
    }
    const std::optional<AuditAnchor> anchor =
        parse_audit_anchor(std::string_view(line).substr(0, space), why_not);
    if (!anchor) {
        return std::nullopt;
    }
    const std::string seen_at = line.substr(space + 1);
    if (!is_seen_at(seen_at)) {
        why_not = "the time it was seen is not a time this program writes";
        return std::nullopt;
    }
    return WitnessedAnchor{*anchor, seen_at};
}

}  // namespace

std::vector<WitnessedAnchor> parse_audit_witness(std::istream& text, const std::string& name,
                                                 std::vector<std::string>& problems) {
    std::vector<WitnessedAnchor> anchors;
    std::string line;
    for (std::size_t number = 1; std::getline(text, line); ++number) {
        if (line.empty() || line.front() == '#') {
            continue;
        }
        std::string why_not;
        if (std::optional<WitnessedAnchor> anchor = parse_line(line, why_not)) {
            anchors.push_back(std::move(*anchor));
        } else {
            // Not the line itself: it may be anything, of any length.
            problems.push_back(name + " line " + std::to_string(number) + ": " +
                               (why_not.size() > 200 ? why_not.substr(0, 200) + "..." : why_not) +
                               "; passed over");
        }
    }
    return anchors;
}

std::string audit_witness_text(const std::string& database, const std::vector<WitnessedAnchor>& anchors) {
    // A path may hold a line break; the comment must stay one line.
    std::string named = database;
    std::replace_if(
        named.begin(), named.end(), [](char c) { return c == '\n' || c == '\r'; }, '?');
    std::string text = "# talus: the end of the audit trail of " + named + " as this computer saw it\n";
    for (const WitnessedAnchor& kept : anchors) {
        text += audit_anchor_text(kept.anchor) + ' ' + kept.seen_at + '\n';
    }
    return text;
}

}  // namespace talus::clinic
