#pragma once
// Space and Esc halt the device at once, whichever screen and widget has the focus, while anything can
// move: an event filter on the whole application. The main window owns one for as long as it lives, so
// changing tabs never loses it.
#include <QObject>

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

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    clinic::RunService& runs_;
};

}  // namespace talus::ui
