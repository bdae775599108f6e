#pragma once
// Runs in the console's words: outcomes, events and times as the clinician reads them.
#include <optional>
#include <string>

#include <QString>

#include "talus/clinic/run_ending.hpp"
#include "talus/sessions/run_event.hpp"
#include "talus/sessions/run_record.hpp"

namespace talus::ui {

/// "completed", "stopped", "emergency stop", "device fault", "interrupted" (no outcome was recorded).
QString outcome_label(const std::optional<sessions::RunOutcome>& outcome);
/// "in progress": a run the device is playing now (it has no outcome yet, like an interrupted one).
QString in_progress_label();
QString event_label(sessions::EventKind kind);
/// An ISO 8601 UTC time as local "2026-12-14 01:45"; the text itself when it cannot be read.
QString iso_to_local_text(const std::string& iso8601);
/// How the run ended, from the ending's facts: "Stopped at 1:05 of the plan; ...".
QString ending_what_happened(const clinic::RunEnding& ending);
/// The same for a jog (ending.jog), whose time is no plan's.
QString jog_ending_what_happened(const clinic::RunEnding& ending);
/// What the log kept of the run, or why it is incomplete.
QString ending_what_was_kept(const clinic::RunEnding& ending);

}  // namespace talus::ui
