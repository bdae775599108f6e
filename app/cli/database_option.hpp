#pragma once
#include <filesystem>
#include <iosfwd>

#include "argument_list.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::cli {

/// --db FILE, or the clinic's database in the user's data directory
/// (QStandardPaths::AppDataLocation/talus.sqlite, e.g. ~/.local/share/talus/talus.sqlite).
std::filesystem::path database_path_from_option(const ArgumentList& arguments);
/// The store at that path; throws sessions::StoreError (exit 2) naming the file when it cannot be opened.
sessions::SessionStore open_database(const ArgumentList& arguments);
/// The same, and what opening did that the user should hear about (permissions tightened, codes that differ
/// only in case) as "talus-cli: note: ..." lines on `notes`.
sessions::SessionStore open_database(const ArgumentList& arguments, std::ostream& notes);

}  // namespace talus::cli
