#pragma once
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "argument_list.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::cli {

/// --db FILE or --db postgresql://..., or the clinic's database in the user's data directory
/// (QStandardPaths::AppDataLocation/talus.sqlite, e.g. ~/.local/share/talus/talus.sqlite).
sessions::StoreLocation database_location_from_option(const ArgumentList& arguments);
/// The same for the commands that read the file itself (db check): a URI is a usage error naming why.
std::filesystem::path database_path_from_option(const ArgumentList& arguments);
/// Whether a command may start a new, empty clinic database where none is. Only `patients add` does (a
/// clinic starts with its first patient); every other command refuses a path with no file, which is most
/// often a mistyped one, rather than answer from an empty clinic as if every patient had gone.
enum class MissingDatabase { kRefuse, kCreate };

/// The store at that path; throws sessions::StoreError (exit 2) naming the file when it cannot be opened,
/// or when there is none and `missing` is kRefuse.
sessions::SessionStore open_database(const ArgumentList& arguments);
/// The same, and what opening did that the user should hear about (permissions tightened, codes that differ
/// only in case, a new database made) as "talus-cli: note: ..." lines on `notes`.
sessions::SessionStore open_database(const ArgumentList& arguments, std::ostream& notes,
                                     MissingDatabase missing = MissingDatabase::kRefuse);
/// The option that names who logs in: --user for every command but `audit`, whose --user filters the list
/// (it takes --as NAME).
enum class LoginOption { kUser, kAs };

/// Opens the store as open_database does, seals its audit trail, and when the database has users logs in
/// the user the login option names, with the password from TALUS_PASSWORD or a prompt: the store then acts
/// as them. Throws (exit 2, nothing changed) without the option, with a wrong password or during the wait
/// after failed logins. A database without users needs no login, and refuses the option.
sessions::SessionStore open_database_as_user(const ArgumentList& arguments, std::ostream& notes,
                                             MissingDatabase missing = MissingDatabase::kRefuse,
                                             LoginOption login = LoginOption::kUser);
/// Records that the acting user read a patient's record (none: records of every patient).
void audit_read(sessions::SessionStore& store, const std::optional<std::string>& patient_code,
                const std::string& detail);

/// Throws sessions::StoreError naming the path when there is no file there, and saying how to start one.
/// A server is never missing: connecting says whether it is there.
void refuse_missing_database(const sessions::StoreLocation& location);

}  // namespace talus::cli
