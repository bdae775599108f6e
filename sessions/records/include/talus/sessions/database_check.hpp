#pragma once
// The whole-file check behind talus-cli db check: everything SQLite can verify (PRAGMA integrity_check,
// PRAGMA foreign_key_check), the schema version, the audit trail's append-only triggers and the accounts
// against the trail's account entries, and what is intact but worth knowing (permissions, codes
// that differ only in case, text an older talus wrote that is not UTF-8). Reads only: no migration, no
// permission change, nothing created.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "talus/sessions/audit_entry.hpp"

namespace talus::sessions {

struct DatabaseCheck {
    std::filesystem::path file;
    /// PRAGMA user_version; absent when the file could not be read as a database at all.
    std::optional<int> schema_version;
    /// What is damaged, each naming where: PRAGMA integrity_check's findings ("Tree 7 page 502 cell 3: ..."),
    std::vector<std::string> integrity_problems;
    /// rows whose reference leads nowhere ("samples: a row refers to runs row that does not exist"),
    std::vector<std::string> foreign_key_problems;
    /// and a schema this program cannot read (not an SQLite file, a version talus never writes).
    std::vector<std::string> schema_problems;
    /// and the audit trail's guard and accounts: a trigger of the append-only audit table dropped or
    /// replaced, an account changed, added or deleted outside talus (account_seal.hpp), each said.
    std::vector<std::string> audit_problems;
    /// Intact, but worth knowing.
    std::vector<std::string> warnings;

    bool intact() const {
        return integrity_problems.empty() && foreign_key_problems.empty() && schema_problems.empty() &&
               audit_problems.empty();
    }
};

/// Throws StoreError naming the file when there is no such file or it cannot be opened at all. With the
/// program's account digest (clinic::account_digest) every account is checked against the trail; without
/// one only accounts deleted are seen.
DatabaseCheck check_database(const std::filesystem::path& file, const AccountDigest& account_digest = {});

}  // namespace talus::sessions
