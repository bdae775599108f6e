#pragma once
// A run's event in the clinician's language: from its code and args (sessions/run_event_code.hpp) when it
// has them, whatever language the console ran in when it was logged. An event without a code (a
// clinician's own note, the device layer's engineering notes, runs logged before codes were kept) and one
// whose args this console cannot read keep their logged message, which is never lost.
#include <QString>

#include "talus/kinematics/foot_side.hpp"
#include "talus/sessions/run_event.hpp"

namespace talus::ui {

/// `side` is the foot the run was mirrored for: a jog's end is logged in the platform's angles.
QString event_words(const sessions::RunEvent& event, kinematics::FootSide side);

/// A device fault's cause in clinical words ("actuator 2 did not follow its command: 4.0 mm off, the bound
/// is 3.0 mm"), from a device_fault's args; empty when they name no cause this console knows.
QString fault_words(const sessions::EventArgs& fault);

}  // namespace talus::ui
