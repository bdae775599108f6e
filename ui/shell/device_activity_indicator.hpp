#pragma once
// Beside the tabs, on every screen: whether the device can move now (a run plays, or it homes; the
// emergency stop stands beside it then, CornerEmergencyStop), or that a stop waits for the patient to be
// checked. Hidden while the device is idle.
// A click goes to the Run screen (the main window connects `clicked`).
#include <functional>

#include <QPushButton>

namespace talus::clinic {
class RunService;
}

namespace talus::ui {

/// Calls `refresh` whenever what the device may do changes: a run's state or end, homing's start and end, a
/// stop latched or acknowledged. For what shows the device's activity on every screen.
void on_device_activity_change(const clinic::RunService& runs, QObject* receiver,
                               std::function<void()> refresh);

class DeviceActivityIndicator : public QPushButton {
    Q_OBJECT
  public:
    explicit DeviceActivityIndicator(const clinic::RunService& runs, QWidget* parent = nullptr);

  protected:
    void changeEvent(QEvent* event) override;

  private:
    /// Shows what the run service is doing now, in the current language.
    void refresh();

    const clinic::RunService& runs_;
};

}  // namespace talus::ui
