#pragma once
// What the program writes out of the database holds health data too (a run exported to CSV, a session
// report, the console's audit witness): owner-only like the database's own files, 0600 files in 0700 folders,
// whatever the umask.
#include <filesystem>
#include <string_view>

namespace talus::sessions {

/// Writes `content` to `file` with mode 0600: written whole beside it (`file` + ".writing", created 0600, so
/// never readable by others even while it is written), then renamed over it; a failure leaves no half file at
/// `file`. Throws StoreError naming the file.
void write_private_file(const std::filesystem::path& file, std::string_view content);

/// A new file at `file` (an old one there is removed first), created 0600 and open for writing: its
/// descriptor, which the caller closes. Throws StoreError naming the file.
int create_private_file(const std::filesystem::path& file);

/// `folder` as a folder only its owner may enter (0700): made with its missing parents (0700 too), or
/// tightened to 0700 when it exists open to its group or others. Throws StoreError naming the folder.
void make_private_folder(const std::filesystem::path& folder);

}  // namespace talus::sessions
