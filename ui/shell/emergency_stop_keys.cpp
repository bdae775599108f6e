#include "shell/emergency_stop_keys.hpp"

#include <QCoreApplication>
#include <QKeyEvent>

#include "talus/clinic/run_service.hpp"

namespace talus::ui {

EmergencyStopKeys::EmergencyStopKeys(clinic::RunService& runs, QObject* parent)
    : QObject(parent), runs_(runs) {
    QCoreApplication::instance()->installEventFilter(this);
}

EmergencyStopKeys::~EmergencyStopKeys() {
    if (QCoreApplication::instance() != nullptr) {
        QCoreApplication::instance()->removeEventFilter(this);
    }
}

bool EmergencyStopKeys::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::KeyPress && runs_.device_active()) {
        const auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == Qt::Key_Space || key->key() == Qt::Key_Escape) {
            runs_.emergency_stop();
            return true;
        }
    }
    return QObject::eventFilter(watched, event);
}

}  // namespace talus::ui
