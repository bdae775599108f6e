#include "shell/emergency_stop_keys.hpp"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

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

bool EmergencyStopKeys::takes_typed_text(const QWidget* widget) {
    if (widget == nullptr || !widget->isEnabled()) {
        return false;
    }
    if (const auto* line = qobject_cast<const QLineEdit*>(widget)) {
        return !line->isReadOnly();
    }
    if (const auto* text = qobject_cast<const QTextEdit*>(widget)) {
        return !text->isReadOnly();
    }
    if (const auto* plain = qobject_cast<const QPlainTextEdit*>(widget)) {
        return !plain->isReadOnly();
    }
    if (const auto* spin = qobject_cast<const QAbstractSpinBox*>(widget)) {
        return !spin->isReadOnly();
    }
    if (const auto* combo = qobject_cast<const QComboBox*>(widget)) {
        return combo->isEditable();
    }
    return false;
}

bool EmergencyStopKeys::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::KeyPress && runs_.device_active()) {
        const auto* key = static_cast<QKeyEvent*>(event);
        // The focus widget, not the receiver: a spin box's or a combo box's own line edit gets the key.
        const bool stops = key->key() == Qt::Key_Escape ||
                           (key->key() == Qt::Key_Space && !takes_typed_text(QApplication::focusWidget()));
        if (stops) {
            runs_.emergency_stop();
            return true;
        }
    }
    return QObject::eventFilter(watched, event);
}

}  // namespace talus::ui
