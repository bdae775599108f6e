#include "database_option.hpp"

#include <ostream>

#include <QStandardPaths>
#include <QString>

namespace talus::cli {

std::filesystem::path database_path_from_option(const ArgumentList& arguments) {
    if (const auto file = arguments.option("db")) {
        if (file->empty()) {
            throw UsageError("--db needs a file name");
        }
        return *file;
    }
    const QString directory = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    if (directory.isEmpty()) {
        throw UsageError("no user data directory is known on this system; give --db FILE");
    }
    return std::filesystem::path(directory.toStdString()) / "talus.sqlite";
}

void refuse_missing_database(const std::filesystem::path& file) {
    std::error_code error;
    if (!std::filesystem::exists(file, error)) {
        throw sessions::StoreError("there is no clinic database at " + file.string() +
                                   " (is the path right?); `talus-cli patients add --code CODE --db " +
                                   file.string() + "` starts a new one there with its first patient");
    }
}

sessions::SessionStore open_database(const ArgumentList& arguments) {
    const std::filesystem::path file = database_path_from_option(arguments);
    refuse_missing_database(file);
    return sessions::SessionStore(file);
}

sessions::SessionStore open_database(const ArgumentList& arguments, std::ostream& notes,
                                     MissingDatabase missing) {
    const std::filesystem::path file = database_path_from_option(arguments);
    std::error_code error;
    const bool existed = std::filesystem::exists(file, error);
    if (missing == MissingDatabase::kRefuse) {
        refuse_missing_database(file);
    }
    sessions::SessionStore store(file);
    if (!existed) {
        notes << "talus-cli: note: made a new, empty clinic database at " << file.string() << "\n";
    }
    for (const std::string& notice : store.notices()) {
        notes << "talus-cli: note: " << notice << "\n";
    }
    return store;
}

}  // namespace talus::cli
