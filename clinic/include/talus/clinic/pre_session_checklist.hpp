#pragma once
// What the clinician confirms at the platform before a run starts: the foot on it (RunRequest::side, the
// foot choice the Run screen and --side make), that the foot is strapped, that the patient's pain-free
// limits were confirmed today, and the patient's pain now (NRS 0-10). RunService::start refuses a run until
// every item is there, and writes the answers as the run's first events; the console and talus-cli ask the
// same items (the Run screen's checklist, talus-cli run's --strapped, --limits-confirmed, --pain-before).
#include <optional>
#include <string>
#include <vector>

#include <QString>

#include "talus/kinematics/foot_side.hpp"
#include "talus/sessions/run_event.hpp"

namespace talus::clinic {

struct PreSessionChecklist {
    bool foot_side_confirmed = false;
    bool foot_strapped = false;
    bool limits_confirmed_today = false;
    /// The patient's pain before the run, 0..10.
    std::optional<int> pain_before;
};

enum class ChecklistItem { kFootSide, kFootStrapped, kLimitsConfirmedToday, kPainBefore };

/// The items not yet answered, in the checklist's order; empty when it is complete.
std::vector<ChecklistItem> missing_items(const PreSessionChecklist& checklist);

/// Why the run must not start with these answers, in the clinician's words (the language of the moment):
/// what is missing, a pain rating outside 0..10, or pain before that already reaches the patient's stop
/// rule. Empty when it may start.
QString checklist_refusal(const PreSessionChecklist& checklist, const std::optional<int>& pain_stop_rule);
/// The same in English for talus-cli and the run's events: the same three cases, or empty.
std::string checklist_refusal_english(const PreSessionChecklist& checklist,
                                      const std::optional<int>& pain_stop_rule);

/// The run's first event: every answer, in English and as the checklist code's args, for the foot it was
/// mirrored for.
sessions::RunEvent checklist_event(const PreSessionChecklist& checklist, kinematics::FootSide side);

/// One item in the clinician's words ("the foot is strapped").
QString checklist_item_words(ChecklistItem item);

}  // namespace talus::clinic
