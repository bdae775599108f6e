#pragma once
// A window that waits for an answer (a file dialog, a question) blocks every other window of the console
// while it is open: the on-screen EMERGENCY STOP buttons stop answering, and only the keys still reach the
// device. So no such window opens while the device can move (a run, a jog, a homing move): a screen asks
// dialog_may_open() first and, when it may not, says no_dialog_now_text() where it reports, and opens
// nothing. The main window names its run service for as long as it lives (a DialogGuard); screens made
// without one (in their own tests) may always open their dialogs.
#include <QString>

namespace talus::clinic {
class RunService;
}

namespace talus::ui {

class DialogGuard {
  public:
    /// `runs` must outlive the guard; one guard at a time (the main window's).
    explicit DialogGuard(const clinic::RunService& runs);
    ~DialogGuard();
    DialogGuard(const DialogGuard&) = delete;
    DialogGuard& operator=(const DialogGuard&) = delete;
};

/// Whether a window that waits for an answer may open now: nothing can move.
bool dialog_may_open();
/// Why not, in the language of the moment (for a Wording: a change of language words it again).
QString no_dialog_now_text();

}  // namespace talus::ui
