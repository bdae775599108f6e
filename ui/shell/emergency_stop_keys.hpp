#pragma once
// The emergency stop by key, whichever screen and widget has the focus, while anything can move: an event
// filter on the whole application, so a focused button can never swallow the key. The main window owns one
// for as long as it lives, so changing tabs never loses it.
//
// Esc always stops. Space stops too, except while the focus is in a field that takes typed text (a line
// edit, a text edit, a spin box, an editable combo box): there it types a space, so that a note typed
// during a run ("Felt ok") never stops the patient, while Esc, never a character of a text, is there for
// the stop in every field.
#include <QObject>

class QWidget;

namespace talus::clinic {
class RunService;
}

namespace talus::ui {

class EmergencyStopKeys : public QObject {
    Q_OBJECT
  public:
    /// Installs itself on the application (which must exist); removes itself when destroyed.
    explicit EmergencyStopKeys(clinic::RunService& runs, QObject* parent = nullptr);
    ~EmergencyStopKeys() override;

    /// Whether `widget` takes typed text (Space types there rather than stops the device).
    static bool takes_typed_text(const QWidget* widget);

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    clinic::RunService& runs_;
};

}  // namespace talus::ui
