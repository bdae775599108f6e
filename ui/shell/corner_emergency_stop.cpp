#include "shell/corner_emergency_stop.hpp"

#include <QEvent>

#include "shell/device_activity_indicator.hpp"
#include "talus/clinic/run_service.hpp"

namespace talus::ui {

CornerEmergencyStop::CornerEmergencyStop(clinic::RunService& runs, QWidget* parent)
    : QPushButton(parent), runs_(runs) {
    setObjectName(QStringLiteral("cornerEmergencyStop"));
    // Space must reach the emergency stop keys, never click a focused button.
    setFocusPolicy(Qt::NoFocus);
    setStyleSheet(
        QStringLiteral("#cornerEmergencyStop { background: #c62828; color: white; font-weight: bold;"
                       " border: 2px solid #7f0000; border-radius: 4px; padding: 2px 10px; }"
                       "#cornerEmergencyStop:pressed { background: #8e0000; }"));
    // On press, as the Run screen's: the device halts before the button is released.
    connect(this, &QPushButton::pressed, &runs_, &clinic::RunService::emergency_stop);
    on_device_activity_change(runs_, this, [this] { refresh(); });
    refresh();
}

void CornerEmergencyStop::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        refresh();
    }
    QPushButton::changeEvent(event);
}

void CornerEmergencyStop::refresh() {
    setText(tr("EMERGENCY STOP (Space or Esc)"));
    setVisible(runs_.running() || runs_.homing());
}

}  // namespace talus::ui
