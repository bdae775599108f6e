#pragma once
// Enter in a form's fields submits the form, as it does in a dialog: the patient's fields save the patient,
// an assessment's fields record it. A spin box first takes what was typed in it, so the value submitted is
// the one on screen. Shift+Enter and Ctrl+Enter are left to the field (a new line in notes).
#include <functional>
#include <initializer_list>

#include <QObject>

class QWidget;

namespace talus::ui {

class EnterSubmits : public QObject {
    Q_OBJECT
  public:
    /// Watches `fields` (owned elsewhere; the filter is a child of `owner`) and calls `submit` on Enter.
    EnterSubmits(QObject* owner, std::initializer_list<QWidget*> fields, std::function<void()> submit);

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    std::function<void()> submit_;
};

}  // namespace talus::ui
