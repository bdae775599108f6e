#pragma once
// A fault shown as a banner across the top of a screen: what happened, and what was kept, in words a
// clinician can act on. It stays until dismissed so that nobody misses it. Its texts are kept as wordings,
// so that a change of language says the same fault in the new language.
#include <QFrame>

#include "common/wording.hpp"

class QLabel;
class QPushButton;

namespace talus::ui {

class FaultBanner : public QFrame {
    Q_OBJECT
  public:
    explicit FaultBanner(QWidget* parent = nullptr);

    void show_fault(Wording what_happened, Wording what_was_kept);
    /// A notice that is not a fault (a stop the clinician asked for): same place, calmer colours.
    void show_notice(Wording message);
    /// Texts already worded elsewhere (they stay as they are when the language changes).
    void show_fault(const QString& what_happened, const QString& what_was_kept);
    void show_notice(const QString& message);
    QString text() const;

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void retranslate();
    void set_colours(const QColor& background, const QColor& border);
    void show_message();

    QLabel* message_ = nullptr;
    QPushButton* dismiss_ = nullptr;
    bool fault_ = false;
    Wording what_happened_;
    Wording what_was_kept_;  // empty for a notice
};

}  // namespace talus::ui
