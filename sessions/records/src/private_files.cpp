#include "private_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "talus/sessions/private_files.hpp"
#include "talus/sessions/store_error.hpp"

namespace talus::sessions::detail {
namespace {

constexpr mode_t kPrivateFile = 0600;
constexpr mode_t kPrivateDirectory = 0700;
constexpr mode_t kGroupAndOthers = 0077;

std::string octal(mode_t mode) {
    char text[8];
    std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(mode & 07777));
    return text;
}

std::string system_reason() {
    return std::strerror(errno);
}

}  // namespace

void create_private_directories(const std::filesystem::path& directory) {
    if (directory.empty()) {
        return;
    }
    std::filesystem::path built;
    for (const std::filesystem::path& part : directory) {
        built /= part;
        if (::mkdir(built.c_str(), kPrivateDirectory) == 0) {
            // mkdir applies the umask; a 0700 directory needs no bits the umask could add, but one that
            // took away the owner's own bits would leave a directory the program cannot use.
            ::chmod(built.c_str(), kPrivateDirectory);
        } else if (errno != EEXIST) {
            throw StoreError(built.string() +
                             ": cannot make the directory for the database: " + system_reason());
        }
    }
}

std::vector<std::filesystem::path> database_companions(const std::filesystem::path& file) {
    return {file.string() + "-wal", file.string() + "-shm", file.string() + "-journal"};
}

std::vector<std::string> make_database_files_private(const std::filesystem::path& file) {
    std::vector<std::string> notes;
    const int created =
        ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, kPrivateFile);
    if (created >= 0) {
        // open() applied the umask, which only ever takes bits away from 0600; fchmod makes it exact.
        ::fchmod(created, kPrivateFile);
        ::close(created);
        return notes;
    }
    if (errno != EEXIST) {
        throw StoreError("cannot be created: " + system_reason());
    }
    std::vector<std::filesystem::path> files{file};
    for (const std::filesystem::path& companion : database_companions(file)) {
        files.push_back(companion);
    }
    for (const std::filesystem::path& path : files) {
        struct stat status {};
        if (::lstat(path.c_str(), &status) != 0 || !S_ISREG(status.st_mode) ||
            (status.st_mode & kGroupAndOthers) == 0) {
            continue;
        }
        const std::string was =
            path.string() + " was open to its group or to others (" + octal(status.st_mode) + ")";
        if (::chmod(path.c_str(), status.st_mode & ~kGroupAndOthers & 07777) == 0) {
            notes.push_back(was + "; it holds health data, so it is now " +
                            octal(status.st_mode & ~kGroupAndOthers) + " (owner only)");
        } else {
            notes.push_back("warning: " + was + " and cannot be made private (" + system_reason() +
                            "); it holds health data: chmod 600 it");
        }
    }
    return notes;
}

}  // namespace talus::sessions::detail

namespace talus::sessions {

int create_private_file(const std::filesystem::path& file) {
    ::unlink(file.c_str());  // an old file keeps its mode, and whoever opened it may read on
    const int created =
        ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, detail::kPrivateFile);
    if (created < 0) {
        throw StoreError(file.string() + ": cannot be created: " + detail::system_reason());
    }
    ::fchmod(created, detail::kPrivateFile);  // open() applied the umask, which only takes bits away
    return created;
}

void write_private_file(const std::filesystem::path& file, std::string_view content) {
    const std::filesystem::path writing = file.string() + ".writing";
    const int out = create_private_file(writing);
    std::size_t written = 0;
    while (written < content.size()) {
        const ssize_t now = ::write(out, content.data() + written, content.size() - written);
        if (now < 0 && errno == EINTR) {
            continue;
        }
        if (now <= 0) {
            const std::string reason = detail::system_reason();
            ::close(out);
            ::unlink(writing.c_str());
            throw StoreError(file.string() + ": writing failed (" + reason + "; disk full?)");
        }
        written += static_cast<std::size_t>(now);
    }
    if (::close(out) != 0 || ::rename(writing.c_str(), file.c_str()) != 0) {
        const std::string reason = detail::system_reason();
        ::unlink(writing.c_str());
        throw StoreError(file.string() + ": cannot be written: " + reason);
    }
}

void make_private_folder(const std::filesystem::path& folder) {
    std::filesystem::path built;
    for (const std::filesystem::path& part : folder) {
        built /= part;
        if (::mkdir(built.c_str(), detail::kPrivateDirectory) == 0) {
            ::chmod(built.c_str(), detail::kPrivateDirectory);
        } else if (errno != EEXIST) {
            throw StoreError(built.string() + ": cannot make the folder: " + detail::system_reason());
        }
    }
    struct stat status {};
    if (::stat(folder.c_str(), &status) != 0 || !S_ISDIR(status.st_mode)) {
        throw StoreError(folder.string() + ": is not a folder");
    }
    if ((status.st_mode & detail::kGroupAndOthers) != 0 &&
        ::chmod(folder.c_str(), detail::kPrivateDirectory) != 0) {
        throw StoreError(folder.string() + ": cannot be made private (" + detail::system_reason() + ")");
    }
}

}  // namespace talus::sessions
