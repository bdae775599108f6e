#include "talus/clinic/audit_witness.hpp"

#include <sodium.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "talus/clinic/accounts.hpp"
#include "talus/sessions/private_files.hpp"

namespace talus::clinic {
namespace {

constexpr const char* kNotAsSeen = "audit_trail_not_as_seen";
constexpr const char* kFirstSeen = "audit_trail_first_seen";

/// The file's name: a digest of where the database is, so that each database has its own and the name
/// says nothing of the path (its first line does, for whoever looks).
std::string file_name_for(const std::string& database) {
    unsigned char digest[crypto_hash_sha256_BYTES];
    crypto_hash_sha256(digest, reinterpret_cast<const unsigned char*>(database.data()), database.size());
    char hex[2 * crypto_hash_sha256_BYTES + 1];
    sodium_bin2hex(hex, sizeof hex, digest, sizeof digest);
    return "audit-witness-" + std::string(hex, 16) + ".txt";
}

std::string now_utc() {
    return iso8601_utc(WallClock::now());
}

/// The words of a break that the trail records: the first broken entry, so that a break already
/// recorded is known again.
std::string break_detail(const AuditVerdict& verdict) {
    return "entry " + std::to_string(*verdict.first_broken_id) + ": " + verdict.reason;
}

bool recorded_already(const std::vector<sessions::AuditEntry>& entries, const std::string& detail) {
    return std::any_of(entries.begin(), entries.end(), [&](const sessions::AuditEntry& entry) {
        return entry.action == kNotAsSeen && entry.detail.starts_with(detail);
    });
}

}  // namespace

AuditWitness::AuditWitness(const std::filesystem::path& folder, const sessions::StoreLocation& database)
    : file_(folder / file_name_for(database.display())), database_(database.display()) {}

std::vector<WitnessedAnchor> AuditWitness::read(std::vector<std::string>& problems) const {
    std::ifstream stream(file_);
    return parse_audit_witness(stream, file_.string(), problems);
}

void AuditWitness::keep(const AuditAnchor& anchor, const std::string& seen_at) {
    std::vector<std::string> ignored;
    std::vector<WitnessedAnchor> anchors = read(ignored);
    if (!anchors.empty() && anchors.back().anchor == anchor) {
        return;
    }
    anchors.push_back({anchor, seen_at});
    if (anchors.size() > kWitnessedAnchors) {
        anchors.erase(anchors.begin(), anchors.end() - static_cast<std::ptrdiff_t>(kWitnessedAnchors));
    }
    write(anchors);
}

void AuditWitness::start_again_from(const AuditAnchor& anchor, const std::string& seen_at) {
    write({{anchor, seen_at}});
}

void AuditWitness::write(const std::vector<WitnessedAnchor>& anchors) const {
    std::error_code error;
    // Owner-only like the database: which databases this console opened, and when, is the clinic's business.
    sessions::make_private_folder(file_.parent_path());
    // Written whole beside it, then renamed over it: a console killed meanwhile leaves the old file.
    const std::filesystem::path next = file_.string() + ".new";
    {
        std::ofstream out(next, std::ios::trunc);
        std::filesystem::permissions(
            next, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write, error);
        out << audit_witness_text(database_, anchors);
        out.flush();
        if (!out) {
            throw std::runtime_error(next.string() + ": cannot be written");
        }
    }
    std::filesystem::rename(next, file_, error);
    if (error) {
        throw std::runtime_error(file_.string() + ": cannot be replaced (" + error.message() + ")");
    }
}

WitnessCheck check_audit_witness(sessions::SessionStore& store, AuditWitness& witness) {
    WitnessCheck check;
    const std::vector<WitnessedAnchor> witnessed = witness.read(check.problems);
    std::vector<AuditAnchor> anchors;
    for (const WitnessedAnchor& kept : witnessed) {
        anchors.push_back(kept.anchor);
    }
    const std::vector<sessions::AuditEntry> entries = store.audit_entries();
    check.verdict = verify_audit_trail(entries, anchors);
    if (check.intact()) {
        if (entries.empty()) {
            return check;
        }
        if (witnessed.empty()) {
            // A trail used before, and no witness of it here: a console new to this database, or a witness
            // removed. Either way what was done to the trail before cannot be checked here; the trail says
            // so once (the witness keeps its end from now on).
            check.first_seen = true;
            const sessions::AuditEntry recorded = store.record_audit(
                {kFirstSeen, std::nullopt,
                 "this computer kept no witness of the trail, which ended at entry " +
                     std::to_string(entries.back().id) + ": what was done to it before is not checked here"});
            witness.keep(audit_anchor_of(recorded), now_utc());
            return check;
        }
        witness.keep(audit_anchor_of(entries.back()), now_utc());  // the end just read and checked
        return check;
    }
    for (const WitnessedAnchor& kept : witnessed) {
        if (!anchor_problem(entries, kept.anchor).empty()) {
            check.not_held = kept;
            break;
        }
    }
    const std::string detail = break_detail(check.verdict);
    if (!recorded_already(entries, detail)) {
        store.record_audit(
            {kNotAsSeen, std::nullopt,
             detail + (check.not_held ? " (this computer saw it on " + check.not_held->seen_at + ")"
                                      : std::string())});
    }
    if (check.not_held) {
        // Reported: from here on the trail is compared with its end as it is now.
        if (const std::optional<sessions::AuditEntry> last = store.last_audit_entry()) {
            witness.start_again_from(audit_anchor_of(*last), now_utc());
        }
    }
    return check;
}

void keep_audit_end(const sessions::SessionStore& store, AuditWitness& witness) {
    if (const std::optional<sessions::AuditEntry> last = store.last_audit_entry()) {
        witness.keep(audit_anchor_of(*last), now_utc());
    }
}

}  // namespace talus::clinic
