#pragma once
// A fault shown as a banner across the top of a screen: what happened, and what was kept, in words a
// clinician can act on. It stays until dismissed so that nobody misses it.
#include <QFrame>

class QLabel;
class QPushButton;

namespace talus::ui {

class FaultBanner : public QFrame {
    Q_OBJECT
  public:
    explicit FaultBanner(QWidget* parent = nullptr);

    void show_fault(const QString& what_happened, const QString& what_was_kept);
    /// A notice that is not a fault (a stop the clinician asked for): same place, calmer colours.
    void show_notice(const QString& message);
    QString text() const;

  private:
    void set_colours(const QColor& background, const QColor& border);

    QLabel* message_ = nullptr;
    QPushButton* dismiss_ = nullptr;
};

}  // namespace talus::ui
