#pragma once
// Why a run did not start (nothing moved, and nothing was recorded): in the clinician's words for the
// console, and the underlying facts for talus-cli, which says them its own way.
#include <string>

#include <QString>

#include "talus/sessions/plan_validation.hpp"

namespace talus::clinic {

struct RunRefusal {
    enum class Reason {
        kDeviceBusy,           // a run or a homing move is under way
        kPlanInvalid,          // it fails validation for this patient and device: see report
        kPlanUnplayable,       // it cannot even be expanded (detail says why)
        kDeviceUnusable,       // the device choice cannot make a driver (detail: the device layer's words)
        kLogNotOpened,         // the run could not be opened in the store (detail: the store's words)
        kAwaitingAcknowledge,  // an emergency stop or a fault is latched: the patient must be checked first
        kSpeedOutOfRange,      // the starting speed is not between 25 % and 100 % of the plan's
        kChecklistIncomplete,  // the pre-session checklist is not complete, or pain before reaches the rule
    };
    Reason reason = Reason::kDeviceBusy;
    /// In the clinician's words, in the language of the moment.
    QString message;
    /// The device layer's, the store's or the plan's own words (for kPlanInvalid, the library's English for
    /// the first violation; for kChecklistIncomplete, what is missing or wrong); empty for kDeviceBusy,
    /// kAwaitingAcknowledge and kSpeedOutOfRange.
    std::string detail;
    /// Every violation, for kPlanInvalid.
    sessions::ValidationReport report;
};

inline RunRefusal refusal(RunRefusal::Reason reason, QString message, std::string detail = {}) {
    RunRefusal refused;
    refused.reason = reason;
    refused.message = std::move(message);
    refused.detail = std::move(detail);
    return refused;
}

}  // namespace talus::clinic
