// talus-cli users: the clinic's accounts. The first user of a database is its admin; after that adding a
// user, changing another's password or role, and disabling or enabling an account take an admin's login
// (--user NAME, TALUS_PASSWORD).
#include <ostream>

#include <nlohmann/json.hpp>

#include "argument_list.hpp"
#include "commands.hpp"
#include "database_option.hpp"
#include "password_prompt.hpp"
#include "talus/clinic/accounts.hpp"

namespace talus::cli {
namespace {

nlohmann::json user_json(const sessions::UserAccount& user) {
    return {
        {"id", user.id},
        {"name", user.name},
        {"role", std::string(sessions::role_name(user.role))},
        {"created_at", user.created_at},
        {"failed_logins", user.failed_logins},
        {"last_failure_at", user.last_failure_at ? nlohmann::json(*user.last_failure_at) : nlohmann::json()},
        {"may_log_in", user.may_log_in()},
        {"disabled_at", user.disabled_at ? nlohmann::json(*user.disabled_at) : nlohmann::json()}};
}

std::string required_name(const ArgumentList& arguments) {
    const auto name = arguments.option("name");
    if (!name || name->empty()) {
        throw UsageError("--name NAME is required: which user?");
    }
    return *name;
}

sessions::UserRole required_role(const ArgumentList& arguments) {
    const auto role_text = arguments.option("role");
    if (!role_text) {
        throw UsageError("--role therapist|admin is required");
    }
    const auto role = sessions::role_from_name(*role_text);
    if (!role) {
        throw UsageError("--role must be therapist or admin, got '" + *role_text + "'");
    }
    return *role;
}

/// The admin logged in with --user, for a change to someone else's account.
const sessions::UserAccount& logged_in(const sessions::SessionStore& store) {
    if (!store.acting_user()) {
        throw UsageError(store.location().display() +
                         " has no users yet (`talus-cli users add --name NAME --role "
                         "admin` creates its admin)");
    }
    return *store.acting_user();
}

int add(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "user", "name", "role"});
    const std::string name = required_name(arguments);
    const sessions::UserRole role = required_role(arguments);
    sessions::SessionStore store = open_database_as_user(arguments, context.err, MissingDatabase::kCreate);
    clinic::Accounts accounts(store);
    // The first user has no one to log in as: their own password comes from TALUS_PASSWORD. After that
    // TALUS_PASSWORD is the admin's, and the new user's comes from TALUS_NEW_PASSWORD.
    const bool first = !accounts.required();
    if (first && role != sessions::UserRole::kAdmin) {
        throw clinic::AccountError("the first user of a database is its admin: add '" + name +
                                   "' with --role admin (therapists come after); nothing was changed");
    }
    const std::string password =
        read_new_password(first ? kPasswordVariable : kNewPasswordVariable, "new password for " + name);
    const sessions::UserAccount added = accounts.add_user(name, role, password, store.acting_user());
    context.out << user_json(added).dump(2) << "\n";
    return kAnswered;
}

int change_role(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "user", "name", "role"});
    const std::string name = required_name(arguments);
    const sessions::UserRole wanted = required_role(arguments);
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    clinic::Accounts accounts(store);
    context.out << user_json(accounts.change_role(name, wanted, logged_in(store))).dump(2) << "\n";
    return kAnswered;
}

int set_may_log_in(const ArgumentList& arguments, CommandContext& context, bool may_log_in) {
    arguments.allow_only({"db", "user", "name"});
    const std::string name = required_name(arguments);
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    clinic::Accounts accounts(store);
    context.out << user_json(accounts.set_may_log_in(name, may_log_in, logged_in(store))).dump(2) << "\n";
    return kAnswered;
}

int list(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "user"});
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    nlohmann::json out = nlohmann::json::array();
    for (const sessions::UserAccount& user : store.users()) {
        out.push_back(user_json(user));
    }
    context.out << out.dump(2) << "\n";
    return kAnswered;
}

int passwd(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "user", "name"});
    const std::string name = required_name(arguments);
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    const sessions::UserAccount& by = logged_in(store);
    clinic::Accounts accounts(store);
    const std::string password = read_new_password(kNewPasswordVariable, "new password for " + name);
    accounts.change_password(name, password, by);
    context.out << user_json(*store.user_by_name(name)).dump(2) << "\n";
    return kAnswered;
}

}  // namespace

int run_users(const std::vector<std::string>& words, CommandContext& context) {
    const ArgumentList arguments(words);
    const auto& action = arguments.positionals();
    constexpr const char* kActions = "add, list, passwd, role, disable or enable";
    if (action.empty()) {
        throw UsageError(std::string("which action? ") + kActions);
    }
    if (action.size() > 1) {
        throw UsageError("unexpected argument '" + action[1] + "'");
    }
    if (action.front() == "add") {
        return add(arguments, context);
    }
    if (action.front() == "list") {
        return list(arguments, context);
    }
    if (action.front() == "passwd") {
        return passwd(arguments, context);
    }
    if (action.front() == "role") {
        return change_role(arguments, context);
    }
    if (action.front() == "disable" || action.front() == "enable") {
        return set_may_log_in(arguments, context, action.front() == "enable");
    }
    throw UsageError("unknown action '" + action.front() + "' (" + kActions + ")");
}

}  // namespace talus::cli
