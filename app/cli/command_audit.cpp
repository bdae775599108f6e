// talus-cli audit: the audit trail, listed (filtered by patient or user), its hash chain checked (against
// anchors kept elsewhere, so that entries cut off its end are seen), or its end printed as an anchor to keep
// elsewhere. Its --user filters the list, so the login is --as NAME; reading the trail takes an admin.
//   audit verify [--anchor ID:HASH[,ID:HASH...]]: exit 0 intact, 1 broken (the first broken entry named, a
//   missing append-only trigger, an account not as the trail last recorded it: each said).
//   audit head: the newest entry as an anchor ({"id", "hash", "anchor"}), for a log kept outside the
//   database.
#include <ostream>

#include <nlohmann/json.hpp>

#include "argument_list.hpp"
#include "commands.hpp"
#include "database_option.hpp"
#include "talus/clinic/accounts.hpp"
#include "talus/clinic/audit_anchor.hpp"
#include "talus/clinic/audit_trail.hpp"

namespace talus::cli {
namespace {

nlohmann::json or_null(const std::optional<std::string>& text) {
    return text ? nlohmann::json(*text) : nlohmann::json();
}

nlohmann::json entry_json(const sessions::AuditEntry& entry) {
    return {{"id", entry.id},
            {"at", entry.at},
            {"user", or_null(entry.user_name)},
            {"action", entry.action},
            {"patient", or_null(entry.patient_code)},
            {"detail", entry.detail},
            {"previous_hash", entry.previous_hash},
            {"hash", entry.hash}};
}

sessions::SessionStore open_as_admin(const ArgumentList& arguments, CommandContext& context) {
    sessions::SessionStore store =
        open_database_as_user(arguments, context.err, MissingDatabase::kRefuse, LoginOption::kAs);
    if (store.acting_user() && store.acting_user()->role != sessions::UserRole::kAdmin) {
        throw clinic::AccountError("only an admin may read the audit trail ('" + store.acting_user()->name +
                                   "' is a therapist)");
    }
    return store;
}

int list(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "as", "patient", "user"});
    sessions::SessionStore store = open_as_admin(arguments, context);
    // Codes and names as the database spells them, so that "ben" finds Ben's entries as a login would.
    sessions::AuditFilter filter{arguments.option("patient"), arguments.option("user")};
    if (filter.patient_code) {
        if (const auto patient = store.patient_by_code(*filter.patient_code)) {
            filter.patient_code = patient->code;
        }
    }
    if (filter.user_name) {
        if (const auto user = store.user_by_name(*filter.user_name)) {
            filter.user_name = user->name;
        }
    }
    nlohmann::json out = nlohmann::json::array();
    for (const sessions::AuditEntry& entry : store.audit_entries(filter)) {
        out.push_back(entry_json(entry));
    }
    context.out << out.dump(2) << "\n";
    return kAnswered;
}

std::vector<clinic::AuditAnchor> anchors_option(const ArgumentList& arguments) {
    std::vector<clinic::AuditAnchor> anchors;
    const auto text = arguments.option("anchor");
    if (!text) {
        return anchors;
    }
    std::size_t start = 0;
    while (start <= text->size()) {
        const std::size_t comma = std::min(text->find(',', start), text->size());
        std::string why_not;
        const auto anchor =
            clinic::parse_audit_anchor(std::string_view(*text).substr(start, comma - start), why_not);
        if (!anchor) {
            throw UsageError("--anchor: " + why_not);
        }
        anchors.push_back(*anchor);
        start = comma + 1;
    }
    return anchors;
}

int head(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "as"});
    sessions::SessionStore store = open_as_admin(arguments, context);
    const std::optional<sessions::AuditEntry> last = store.last_audit_entry();
    if (!last) {
        context.out << "null\n";
        context.err << "talus-cli audit head: the audit trail of " << store.file().string() << " is empty\n";
        return kAnswered;
    }
    const clinic::AuditAnchor anchor = clinic::audit_anchor_of(*last);
    context.out << nlohmann::json{{"id", anchor.id},
                                  {"hash", anchor.hash},
                                  {"at", last->at},
                                  {"anchor", clinic::audit_anchor_text(anchor)}}
                       .dump(2)
                << "\n";
    return kAnswered;
}

int verify(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "as", "anchor"});
    const std::vector<clinic::AuditAnchor> anchors = anchors_option(arguments);
    sessions::SessionStore store = open_as_admin(arguments, context);
    const clinic::AuditVerdict verdict = clinic::verify_audit_trail(store.audit_entries(), anchors);
    // An intact chain proves little if the table no longer refuses changes, or if the accounts it vouches
    // for were changed beside it.
    const std::vector<std::string> guard = store.audit_guard_problems();
    const std::vector<std::string> accounts = store.account_seal_problems();
    const bool intact = verdict.intact() && guard.empty() && accounts.empty();
    nlohmann::json out{{"intact", intact},
                       {"entries", verdict.entries},
                       {"anchors_checked", anchors.size()},
                       {"append_only", guard},
                       {"accounts", accounts}};
    if (!verdict.intact()) {
        out["first_broken_id"] = *verdict.first_broken_id;
        out["reason"] = verdict.reason;
    }
    context.out << out.dump(2) << "\n";
    if (intact) {
        return kAnswered;
    }
    const std::string trail = "talus-cli audit verify: the audit trail of " + store.file().string();
    if (!verdict.intact()) {
        context.err << trail << " is broken at entry " << *verdict.first_broken_id << ": " << verdict.reason
                    << "\n";
    }
    for (const std::string& problem : guard) {
        context.err << trail << " is not append-only: " << problem << "\n";
    }
    for (const std::string& problem : accounts) {
        context.err << "talus-cli audit verify: an account is not as the trail recorded it: " << problem
                    << "\n";
    }
    return kAnswerIsNo;
}

}  // namespace

int run_audit(const std::vector<std::string>& words, CommandContext& context) {
    const ArgumentList arguments(words);
    const auto& action = arguments.positionals();
    if (action.empty()) {
        throw UsageError("which action? list, verify or head");
    }
    if (action.size() > 1) {
        throw UsageError("unexpected argument '" + action[1] + "'");
    }
    if (action.front() == "list") {
        return list(arguments, context);
    }
    if (action.front() == "verify") {
        return verify(arguments, context);
    }
    if (action.front() == "head") {
        return head(arguments, context);
    }
    throw UsageError("unknown action '" + action.front() + "' (list, verify or head)");
}

}  // namespace talus::cli
