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

sessions::SessionStore open_database(const ArgumentList& arguments) {
    return sessions::SessionStore(database_path_from_option(arguments));
}

sessions::SessionStore open_database(const ArgumentList& arguments, std::ostream& notes) {
    sessions::SessionStore store(database_path_from_option(arguments));
    for (const std::string& notice : store.notices()) {
        notes << "talus-cli: note: " << notice << "\n";
    }
    return store;
}

}  // namespace talus::cli
