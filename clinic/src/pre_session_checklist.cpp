#include "talus/clinic/pre_session_checklist.hpp"

#include <QCoreApplication>
#include <QStringList>

#include "talus/sessions/pain_rating.hpp"
#include "talus/sessions/run_event_code.hpp"

namespace talus::clinic {
namespace {

// lupdate files free-function tr() calls under the enclosing namespace: that is their context.
QString tr(const char* text) {
    return QCoreApplication::translate("talus::clinic", text);
}

std::string english_item(ChecklistItem item) {
    switch (item) {
        case ChecklistItem::kFootSide:
            return "the foot on the platform confirmed";
        case ChecklistItem::kFootStrapped:
            return "the foot strapped";
        case ChecklistItem::kLimitsConfirmedToday:
            return "the pain-free limits confirmed today";
        case ChecklistItem::kPainBefore:
            return "the pain before the run (0-10)";
    }
    return {};
}

}  // namespace

std::vector<ChecklistItem> missing_items(const PreSessionChecklist& checklist) {
    std::vector<ChecklistItem> missing;
    if (!checklist.foot_side_confirmed) {
        missing.push_back(ChecklistItem::kFootSide);
    }
    if (!checklist.foot_strapped) {
        missing.push_back(ChecklistItem::kFootStrapped);
    }
    if (!checklist.limits_confirmed_today) {
        missing.push_back(ChecklistItem::kLimitsConfirmedToday);
    }
    if (!checklist.pain_before) {
        missing.push_back(ChecklistItem::kPainBefore);
    }
    return missing;
}

QString checklist_item_words(ChecklistItem item) {
    switch (item) {
        case ChecklistItem::kFootSide:
            return tr("the foot on the platform is confirmed");
        case ChecklistItem::kFootStrapped:
            return tr("the foot is strapped");
        case ChecklistItem::kLimitsConfirmedToday:
            return tr("the pain-free limits were confirmed today");
        case ChecklistItem::kPainBefore:
            return tr("the pain before the run is rated (0-10)");
    }
    return {};
}

QString checklist_refusal(const PreSessionChecklist& checklist, const std::optional<int>& pain_stop_rule) {
    if (const auto missing = missing_items(checklist); !missing.empty()) {
        QStringList words;
        for (const ChecklistItem item : missing) {
            words << checklist_item_words(item);
        }
        return tr("The pre-session checklist is not complete. Still to confirm: %1.")
            .arg(words.join(QStringLiteral("; ")));
    }
    const int pain = *checklist.pain_before;
    if (sessions::pain_rating_problem(pain, "pain before")) {
        return tr("The pain before the run must be from 0 to 10, not %1.").arg(pain);
    }
    if (sessions::pain_reaches_stop_rule(pain, pain_stop_rule)) {
        return tr("The pain before the run (%1/10) already reaches this patient's stop rule (%2): the "
                  "session "
                  "does not start.")
            .arg(pain)
            .arg(*pain_stop_rule);
    }
    return {};
}

std::string checklist_refusal_english(const PreSessionChecklist& checklist,
                                      const std::optional<int>& pain_stop_rule) {
    if (const auto missing = missing_items(checklist); !missing.empty()) {
        std::string words;
        for (const ChecklistItem item : missing) {
            words += (words.empty() ? "" : "; ") + english_item(item);
        }
        return "the pre-session checklist is not complete; missing: " + words;
    }
    if (const auto problem = sessions::pain_rating_problem(*checklist.pain_before, "pain before")) {
        return *problem;
    }
    if (sessions::pain_reaches_stop_rule(*checklist.pain_before, pain_stop_rule)) {
        return "pain before (" + std::to_string(*checklist.pain_before) +
               "/10) already reaches the patient's "
               "stop rule (" +
               std::to_string(*pain_stop_rule) + "): the session does not start";
    }
    return {};
}

sessions::RunEvent checklist_event(const PreSessionChecklist& checklist, kinematics::FootSide side) {
    using sessions::event_code::yes_no_arg;
    const std::string side_name(kinematics::kFootSideNames.name(side));
    sessions::RunEvent event;
    event.kind = sessions::EventKind::kNote;
    event.message =
        "Pre-session checklist: foot on the platform confirmed: " +
        yes_no_arg(checklist.foot_side_confirmed) + " (" + side_name +
        "); foot strapped: " + yes_no_arg(checklist.foot_strapped) +
        "; pain-free limits confirmed today: " + yes_no_arg(checklist.limits_confirmed_today) +
        "; pain before: " +
        (checklist.pain_before ? std::to_string(*checklist.pain_before) + "/10" : std::string("not rated")) +
        ".";
    event.code = sessions::event_code::kChecklist;
    event.args = {{"side", side_name},
                  {"side_confirmed", yes_no_arg(checklist.foot_side_confirmed)},
                  {"strapped", yes_no_arg(checklist.foot_strapped)},
                  {"limits_confirmed", yes_no_arg(checklist.limits_confirmed_today)}};
    if (checklist.pain_before) {
        event.args["pain_before"] = std::to_string(*checklist.pain_before);
    }
    return event;
}

}  // namespace talus::clinic
