#include "shell/device_activity_indicator.hpp"

#include <QEvent>

#include "talus/clinic/run_service.hpp"

namespace talus::ui {

void on_device_activity_change(const clinic::RunService& runs, QObject* receiver,
                               std::function<void()> refresh) {
    QObject::connect(&runs, &clinic::RunService::state_changed, receiver, refresh);
    QObject::connect(&runs, &clinic::RunService::finished, receiver, refresh);
    QObject::connect(&runs, &clinic::RunService::homing_started, receiver, refresh);
    QObject::connect(&runs, &clinic::RunService::homed, receiver, refresh);
    QObject::connect(&runs, &clinic::RunService::home_failed, receiver, refresh);
    QObject::connect(&runs, &clinic::RunService::latch_changed, receiver, refresh);
}

DeviceActivityIndicator::DeviceActivityIndicator(const clinic::RunService& runs, QWidget* parent)
    : QPushButton(parent), runs_(runs) {
    setObjectName(QStringLiteral("deviceActivity"));
    // Space must reach the emergency stop, never click this.
    setFocusPolicy(Qt::NoFocus);
    setCursor(Qt::PointingHandCursor);
    on_device_activity_change(runs_, this, [this] { refresh(); });
    refresh();
}

void DeviceActivityIndicator::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        refresh();
    }
    QPushButton::changeEvent(event);
}

void DeviceActivityIndicator::refresh() {
    QString text;
    QString colours;
    if (runs_.running()) {
        text = tr("● Run in progress");  // the emergency stop beside it (CornerEmergencyStop)
        colours = QStringLiteral("background: #c62828; color: white; border: 2px solid #7f0000;");
    } else if (runs_.homing()) {
        text = tr("● Homing");
        colours = QStringLiteral("background: #c62828; color: white; border: 2px solid #7f0000;");
    } else if (runs_.latch() && runs_.latch()->halt_unconfirmed) {
        // Not "halted": the device never said so. The most urgent thing on any screen.
        text = tr("⚠ STOP NOT CONFIRMED: use the platform's hardware emergency stop");
        colours = QStringLiteral("background: #c62828; color: white; border: 2px solid #7f0000;");
    } else if (runs_.awaiting_acknowledge()) {
        text = tr("⚠ Halted: check the patient, then acknowledge on the Run screen");
        colours = QStringLiteral("background: #fff4ce; color: #1a1a1a; border: 2px solid #c62828;");
    }
    setText(text);
    setToolTip(text.isEmpty() ? QString() : tr("Go to the Run screen"));
    setStyleSheet(
        QStringLiteral("#deviceActivity { %1 font-weight: bold; padding: 2px 8px; border-radius: 4px; }")
            .arg(colours));
    setVisible(!text.isEmpty());
}

}  // namespace talus::ui
