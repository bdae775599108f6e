#pragma once
// The text of a console's audit witness file (audit_witness.hpp): a first comment line naming the database,
// then one anchor per line, oldest first, "ID:HASH SEEN-AT" (the anchor as audit_anchor.hpp writes it, one
// space, when this computer saw it, ISO 8601 UTC). Read and written here, apart from the file, so that the
// reader can be fuzzed without a file system (tests/fuzz/audit_witness.cpp).
#include <istream>
#include <string>
#include <vector>

#include "talus/clinic/audit_anchor.hpp"

namespace talus::clinic {

struct WitnessedAnchor {
    AuditAnchor anchor;
    std::string seen_at;  // ISO 8601 UTC, as the console wrote it
    bool operator==(const WitnessedAnchor&) const = default;
};

/// The anchors of a witness file's text, oldest first. Empty lines and lines that start with '#' are
/// comments. Any other line that is not an anchor, one space and a time of at most 32 printable ASCII
/// characters is passed over and said in `problems` ("NAME line N: what is wrong; passed over"): a file
/// damaged or edited by hand must neither stop the console nor be trusted.
std::vector<WitnessedAnchor> parse_audit_witness(std::istream& text, const std::string& name,
                                                 std::vector<std::string>& problems);

/// The text of a witness file of `database` that holds `anchors`.
std::string audit_witness_text(const std::string& database, const std::vector<WitnessedAnchor>& anchors);

}  // namespace talus::clinic
