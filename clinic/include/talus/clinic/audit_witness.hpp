#pragma once
// What this computer saw of a database's audit trail, kept outside the database: the trail's end (an
// anchor, audit_anchor.hpp) each time the console opened the database or someone logged in. An anchor
// shows entries cut off the trail's end only if somebody kept one; a clinic may not, so the console keeps
// its own, in a file per database under its data folder, which those who can edit the database (a server's
// administrator, someone with the file) do not reach from there.
//
// At the start and when the database changes, the console checks the whole trail (the chain, and every
// anchor it kept) with check_audit_witness. A cut or rewritten trail is said on the screen and recorded in
// the trail itself ("audit_trail_not_as_seen"); the witness then keeps the trail's new end, so that one cut
// is reported once by each console and a further one is seen again. A chain broken inside (an entry changed)
// stays broken, and is said at every start; it is recorded once.
//
// A trail with entries and no witness here is recorded once as "audit_trail_first_seen": a console new to
// an existing database is normal, and a witness removed to hide a cut is then seen in the trail itself.
//
// The file holds numbers and hashes, nothing of a patient: "ID:HASH SEEN-AT" lines, the newest last, at
// most kWitnessedAnchors of them, owner-only.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "talus/clinic/audit_anchor.hpp"
#include "talus/clinic/audit_trail.hpp"
#include "talus/clinic/audit_witness_text.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::clinic {

inline constexpr std::size_t kWitnessedAnchors = 32;

class AuditWitness {
  public:
    /// The witness of `database` in `folder` (the file is made when an anchor is first kept).
    AuditWitness(const std::filesystem::path& folder, const sessions::StoreLocation& database);

    const std::filesystem::path& file() const { return file_; }
    /// What the file holds, oldest first (parse_audit_witness: a line that is not an anchor is passed over
    /// and said in `problems`).
    std::vector<WitnessedAnchor> read(std::vector<std::string>& problems) const;
    /// Keeps `anchor` as the newest, unless it is the newest already; the oldest go past kWitnessedAnchors.
    /// Throws std::runtime_error naming the file when it cannot be written.
    void keep(const AuditAnchor& anchor, const std::string& seen_at);
    /// Forgets every anchor but the newest, `anchor` (after a cut has been reported).
    void start_again_from(const AuditAnchor& anchor, const std::string& seen_at);

  private:
    void write(const std::vector<WitnessedAnchor>& anchors) const;

    std::filesystem::path file_;
    std::string database_;
};

struct WitnessCheck {
    AuditVerdict verdict;
    /// The oldest anchor the trail no longer holds (a cut, or a rewritten end), when that is what broke.
    std::optional<WitnessedAnchor> not_held;
    /// Lines of the witness file that were passed over.
    std::vector<std::string> problems;
    /// The trail has entries but this computer kept no witness of it (a console new to the database, which
    /// is normal, or a witness file removed): recorded in the trail as "audit_trail_first_seen", once.
    bool first_seen = false;
    bool intact() const { return verdict.intact(); }
};

/// Checks `store`'s whole trail against the witness (see above), reports a break in the trail once, and
/// keeps the trail's end. The store must be sealed (seal_audit_trail).
WitnessCheck check_audit_witness(sessions::SessionStore& store, AuditWitness& witness);
/// Keeps the trail's end (its newest entry only is read): at a login, and as the console closes.
void keep_audit_end(const sessions::SessionStore& store, AuditWitness& witness);

}  // namespace talus::clinic
