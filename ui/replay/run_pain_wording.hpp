#pragma once
// The pain recorded with one run, in a clinician's words, for the Replay screen and the session report:
// the ratings before and after, each press of the Pain button (when, where the foot was, its rating and
// whether it reached the patient's stop rule), and where the reached angles came from.
#include <QStringList>

#include "talus/sessions/run_summary.hpp"

namespace talus::ui {

/// One line each: the ratings, then every Pain button press, by time.
QStringList run_pain_lines(const sessions::RunSummary& summary);
/// Which assessment the pain-free limits are, or that there was none.
QString assessment_in_force_text(const sessions::RunSummary& summary);

}  // namespace talus::ui
