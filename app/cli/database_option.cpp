#include "database_option.hpp"

#include <ostream>

#include <QStandardPaths>
#include <QString>

#include "password_prompt.hpp"
#include "talus/clinic/accounts.hpp"
#include "talus/clinic/audit_trail.hpp"

namespace talus::cli {

namespace {

std::filesystem::path default_database_file() {
    const QString directory = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    if (directory.isEmpty()) {
        throw UsageError("no user data directory is known on this system; give --db FILE");
    }
    return std::filesystem::path(directory.toStdString()) / "talus.sqlite";
}

}  // namespace

sessions::StoreLocation database_location_from_option(const ArgumentList& arguments) {
    if (const auto text = arguments.option("db")) {
        if (text->empty()) {
            throw UsageError("--db needs a file name or a postgresql:// URI");
        }
        try {
            return sessions::StoreLocation::parse(*text);
        } catch (const sessions::StoreError& error) {
            throw UsageError(std::string("--db: ") + error.what());
        }
    }
    return default_database_file();
}

std::filesystem::path database_path_from_option(const ArgumentList& arguments) {
    const sessions::StoreLocation location = database_location_from_option(arguments);
    if (!location.is_file()) {
        throw UsageError("--db " + location.display() +
                         ": this command reads a database file; a PostgreSQL server checks its own");
    }
    return location.file();
}

void refuse_missing_database(const sessions::StoreLocation& location) {
    if (!location.is_file()) {
        return;
    }
    const std::filesystem::path& file = location.file();
    std::error_code error;
    if (!std::filesystem::exists(file, error)) {
        throw sessions::StoreError("there is no clinic database at " + file.string() +
                                   " (is the path right?); `talus-cli patients add --code CODE --db " +
                                   file.string() + "` starts a new one there with its first patient");
    }
}

sessions::SessionStore open_database(const ArgumentList& arguments) {
    const sessions::StoreLocation location = database_location_from_option(arguments);
    refuse_missing_database(location);
    return sessions::SessionStore(location);
}

namespace {

void log_in_if_required(sessions::SessionStore& store, const ArgumentList& arguments, LoginOption login) {
    const std::string option = login == LoginOption::kAs ? "as" : "user";
    const std::optional<std::string> name = arguments.option(option);
    clinic::Accounts accounts(store);
    if (!accounts.required()) {
        if (name) {
            throw UsageError("--" + option + " " + *name + ": " + store.file().string() +
                             " has no users yet, so it needs no login (`talus-cli users add --name NAME "
                             "--role admin` creates its admin)");
        }
        return;
    }
    if (!name || name->empty()) {
        throw UsageError(store.file().string() + " has user accounts: give --" + option +
                         " NAME (the password comes from TALUS_PASSWORD or a prompt); nothing was done");
    }
    const std::string password = read_password(kPasswordVariable, "password for " + *name);
    accounts.log_in(*name, password);
}

}  // namespace

sessions::SessionStore open_database_as_user(const ArgumentList& arguments, std::ostream& notes,
                                             MissingDatabase missing, LoginOption login) {
    sessions::SessionStore store = open_database(arguments, notes, missing);
    clinic::seal_audit_trail(store);
    log_in_if_required(store, arguments, login);
    return store;
}

void audit_read(sessions::SessionStore& store, const std::optional<std::string>& patient_code,
                const std::string& detail) {
    store.record_audit({"patient_read", patient_code, detail});
}

sessions::SessionStore open_database(const ArgumentList& arguments, std::ostream& notes,
                                     MissingDatabase missing) {
    const sessions::StoreLocation location = database_location_from_option(arguments);
    std::error_code error;
    const bool existed = !location.is_file() || std::filesystem::exists(location.file(), error);
    if (missing == MissingDatabase::kRefuse) {
        refuse_missing_database(location);
    }
    sessions::SessionStore store(location);
    if (!existed) {
        notes << "talus-cli: note: made a new, empty clinic database at " << location.display() << "\n";
    }
    for (const std::string& notice : store.notices()) {
        notes << "talus-cli: note: " << notice << "\n";
    }
    return store;
}

}  // namespace talus::cli
