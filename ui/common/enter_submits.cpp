#include "common/enter_submits.hpp"

#include <QAbstractSpinBox>
#include <QKeyEvent>
#include <QWidget>

namespace talus::ui {

EnterSubmits::EnterSubmits(QObject* owner, std::initializer_list<QWidget*> fields,
                           std::function<void()> submit)
    : QObject(owner), submit_(std::move(submit)) {
    for (QWidget* field : fields) {
        field->installEventFilter(this);
    }
}

bool EnterSubmits::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::KeyPress) {
        return QObject::eventFilter(watched, event);
    }
    const auto* key = static_cast<QKeyEvent*>(event);
    const bool enter = key->key() == Qt::Key_Return || key->key() == Qt::Key_Enter;
    const Qt::KeyboardModifiers modifiers = key->modifiers() & ~Qt::KeypadModifier;
    if (!enter || modifiers != Qt::NoModifier) {
        return QObject::eventFilter(watched, event);
    }
    if (auto* spin_box = qobject_cast<QAbstractSpinBox*>(watched)) {
        spin_box->interpretText();
    }
    submit_();
    return true;
}

}  // namespace talus::ui
