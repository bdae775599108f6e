// talus-cli db: the clinic's database file itself.
//   db check [--db FILE]: is it intact? Reads the whole file (PRAGMA integrity_check and foreign_key_check),
//     its schema version, the audit trail's append-only triggers and the accounts against the trail, and
//     changes nothing. Exit 0 intact, 1 damaged (what, on stderr and in the
//     JSON), 2 bad input (no such file, cannot be opened).
//   db recover RECOVERY-FILE [--db FILE]: adds what a run saved outside the database (disk full, server
//     away) to its run. Exit 0 imported, 2 bad input (not a recovery file, not this database's run, imported
//     before). The file is left: it can be deleted.
//   db recover --all [--db FILE|URI]: imports every file that waits for the database (as `db waiting` lists
//     them) and removes each one imported, as the console's Settings do. Exit 0 when every one was imported
//     (or none waits), 1 when some could not be (each named, with why, on stderr and in the JSON).
//   db waiting [--db FILE|URI]: lists the recovery files that wait for the database (clinic/waiting_run_log).
//   db copy --from FILE --to URI [--user ADMIN]: moves the clinic in FILE to an empty PostgreSQL database
//     (sessions/clinic_copy.hpp), every table's rows counted on both sides; a file with users needs its
//     admin logged in, and its audit trail records the copy before it is copied. Exit 0 copied, 2 refused
//     (not empty, counts that differ, no server), with nothing committed.
#include <ostream>

#include <nlohmann/json.hpp>

#include "argument_list.hpp"
#include "commands.hpp"
#include "database_option.hpp"
#include "password_prompt.hpp"
#include "talus/clinic/accounts.hpp"
#include "talus/clinic/audit_trail.hpp"
#include "talus/clinic/waiting_run_log.hpp"
#include "talus/sessions/clinic_copy.hpp"
#include "talus/sessions/database_check.hpp"
#include "talus/sessions/run_recovery.hpp"

namespace talus::cli {
namespace {

nlohmann::json lines_json(const std::vector<std::string>& lines) {
    nlohmann::json out = nlohmann::json::array();
    for (const std::string& line : lines) {
        out.push_back(line);
    }
    return out;
}

int check(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db"});
    const sessions::DatabaseCheck check =
        sessions::check_database(database_path_from_option(arguments), &clinic::account_digest);
    const nlohmann::json out{
        {"file", check.file.string()},
        {"intact", check.intact()},
        {"schema_version", check.schema_version ? nlohmann::json(*check.schema_version) : nlohmann::json()},
        {"integrity", check.integrity_problems.empty() && check.schema_problems.empty()
                          ? nlohmann::json::array({"ok"})
                          : lines_json(check.integrity_problems)},
        {"foreign_keys", lines_json(check.foreign_key_problems)},
        {"schema_problems", lines_json(check.schema_problems)},
        {"audit", lines_json(check.audit_problems)},
        {"warnings", lines_json(check.warnings)},
    };
    context.out << out.dump(2) << "\n";
    for (const std::string& warning : check.warnings) {
        context.err << "talus-cli db check: note: " << warning << "\n";
    }
    if (check.intact()) {
        return kAnswered;
    }
    context.err << "talus-cli db check: " << check.file.string() << " is damaged:\n";
    for (const auto* lines : {&check.schema_problems, &check.integrity_problems, &check.foreign_key_problems,
                              &check.audit_problems}) {
        for (const std::string& line : *lines) {
            context.err << "  " << line << "\n";
        }
    }
    return kAnswerIsNo;
}

nlohmann::json waiting_json(const clinic::WaitingRunLog& log) {
    const std::string why_not = log.why_not_importable();
    return {{"file", log.file.file.string()},
            {"run_id", log.file.problem.empty() ? nlohmann::json(log.file.header.run_id) : nlohmann::json()},
            {"patient", log.run ? nlohmann::json(log.run->patient_code) : nlohmann::json()},
            {"created_at", log.file.header.created_at},
            {"size_bytes", log.file.size_bytes},
            {"importable", why_not.empty()},
            {"why_not", why_not.empty() ? nlohmann::json() : nlohmann::json(why_not)}};
}

int waiting(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "user"});
    if (arguments.positionals().size() > 1) {
        throw UsageError("unexpected argument '" + arguments.positionals()[1] + "'");
    }
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    nlohmann::json out = nlohmann::json::array();
    for (const clinic::WaitingRunLog& log : clinic::waiting_run_logs(store, std::nullopt)) {
        out.push_back(waiting_json(log));
    }
    context.out << out.dump(2) << "\n";
    return kAnswered;
}

/// What an import added, and what of the file the run held already.
nlohmann::json recovered_json(const sessions::RecoveredRows& rows) {
    return {{"run_id", rows.run_id},
            {"samples", rows.samples},
            {"measurements", rows.measurements},
            {"events", rows.events},
            {"already_there",
             {{"samples", rows.samples_there},
              {"measurements", rows.measurements_there},
              {"events", rows.events_there}}},
            {"outcome",
             rows.outcome ? nlohmann::json(std::string(outcome_name(*rows.outcome))) : nlohmann::json()}};
}

int recover_all(const ArgumentList& arguments, CommandContext& context) {
    if (arguments.positionals().size() > 1) {
        throw UsageError("db recover --all imports every waiting file: no file is named with it");
    }
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    nlohmann::json imported = nlohmann::json::array();
    nlohmann::json refused = nlohmann::json::array();
    // A run playing on this PC holds its file's lock, and is refused as still writing to it.
    for (const clinic::RunLogImportAttempt& attempt : clinic::import_waiting_run_logs(store, std::nullopt)) {
        const std::string file = attempt.log.file.file.string();
        if (!attempt.imported) {
            refused.push_back({{"file", file}, {"why", attempt.refusal}});
            context.err << "talus-cli db recover: " << attempt.refusal << "\n";
            continue;
        }
        nlohmann::json rows = recovered_json(attempt.imported->rows);
        rows["file"] = file;
        imported.push_back(std::move(rows));
        if (!attempt.imported->file_not_removed.empty()) {
            context.err << "talus-cli db recover: " << attempt.imported->file_not_removed << "\n";
        }
    }
    context.out << nlohmann::json{{"imported", imported}, {"not_imported", refused}}.dump(2) << "\n";
    context.err << "talus-cli db recover: " << imported.size() << " imported, " << refused.size()
                << " not imported\n";
    return refused.empty() ? kAnswered : kAnswerIsNo;
}

int recover(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "user", "all"});
    if (arguments.flag("all")) {
        return recover_all(arguments, context);
    }
    const auto& positionals = arguments.positionals();
    if (positionals.size() != 2) {
        throw UsageError(positionals.size() < 2 ? "which recovery file? db recover FILE"
                                                : "unexpected argument '" + positionals[2] + "'");
    }
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    const sessions::RecoveredRows recovered = sessions::import_run_recovery(store, positionals[1]);
    context.out << recovered_json(recovered).dump(2) << "\n";
    context.err << "talus-cli db recover: imported into run " << recovered.run_id << "; " << positionals[1]
                << " can be deleted\n";
    return kAnswered;
}

sessions::StoreLocation location_option(const ArgumentList& arguments, const std::string& name) {
    const auto text = arguments.option(name);
    if (!text || text->empty()) {
        throw UsageError("db copy needs --" + name + (name == "from" ? " FILE" : " postgresql://..."));
    }
    try {
        return sessions::StoreLocation::parse(*text);
    } catch (const sessions::StoreError& error) {
        throw UsageError("--" + name + ": " + error.what());
    }
}

/// A file with accounts is copied by its admin only, and says so in its own trail first.
void authorise_copy(const sessions::StoreLocation& from, const sessions::StoreLocation& to,
                    const ArgumentList& arguments) {
    sessions::SessionStore store(from);
    clinic::seal_audit_trail(store);
    clinic::Accounts accounts(store);
    if (!accounts.required()) {
        return;
    }
    const auto name = arguments.option("user");
    if (!name || name->empty()) {
        throw UsageError(from.display() +
                         " has user accounts: give --user ADMIN (the password comes from TALUS_PASSWORD or a "
                         "prompt); nothing was copied");
    }
    const sessions::UserAccount user =
        accounts.log_in(*name, read_password(kPasswordVariable, "password for " + *name));
    if (user.role != sessions::UserRole::kAdmin) {
        throw UsageError(*name + " is not an admin: only an admin copies a clinic; nothing was copied");
    }
    store.record_audit({"clinic_copied", std::nullopt, "every record copied to " + to.display()});
}

int copy(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"from", "to", "user"});
    if (arguments.positionals().size() > 1) {
        throw UsageError("unexpected argument '" + arguments.positionals()[1] + "'");
    }
    const sessions::StoreLocation from = location_option(arguments, "from");
    const sessions::StoreLocation to = location_option(arguments, "to");
    if (!from.is_file() || to.is_file()) {
        throw UsageError(
            "db copy copies a database file (--from FILE) to a PostgreSQL server (--to "
            "postgresql://...)");
    }
    refuse_missing_database(from);
    authorise_copy(from, to, arguments);
    const sessions::ClinicCopy copied = sessions::copy_clinic(from, to);
    nlohmann::json tables = nlohmann::json::object();
    std::int64_t total = 0;
    for (const sessions::CopiedTable& table : copied.tables) {
        tables[table.table] = table.rows;
        total += table.rows;
    }
    context.out << nlohmann::json{{"from", from.display()}, {"to", to.display()}, {"rows", tables}}.dump(2)
                << "\n";
    context.err << "talus-cli db copy: copied " << total << " rows from " << from.display() << " to "
                << to.display() << "; every table's count matches\n";
    return kAnswered;
}

}  // namespace

int run_db(const std::vector<std::string>& words, CommandContext& context) {
    const ArgumentList arguments(words, {"all"});
    const auto& action = arguments.positionals();
    if (action.empty()) {
        throw UsageError("which action? check, recover, waiting or copy");
    }
    if (action.front() == "check") {
        if (action.size() > 1) {
            throw UsageError("unexpected argument '" + action[1] + "'");
        }
        return check(arguments, context);
    }
    if (action.front() == "recover") {
        return recover(arguments, context);
    }
    if (action.front() == "waiting") {
        return waiting(arguments, context);
    }
    if (action.front() == "copy") {
        return copy(arguments, context);
    }
    throw UsageError("unknown action '" + action.front() + "' (check, recover, waiting or copy)");
}

}  // namespace talus::cli
