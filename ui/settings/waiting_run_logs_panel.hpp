#pragma once
// The Settings screen's run logs that wait outside the database: what runs saved to recovery files while
// the database would not take their rows (a server away, a full disk), listed for the database open now
// and imported into their runs on the clinician's word. Looked for again when the database changes, a run
// ends, the screen is shown, or on asking.
#include <QGroupBox>

#include "common/wording.hpp"

class QLabel;
class QPushButton;
class QTableView;

namespace talus::clinic {
class Clinic;
}

namespace talus::ui {

class WaitingRunLogModel;

class WaitingRunLogsPanel : public QGroupBox {
    Q_OBJECT
  public:
    explicit WaitingRunLogsPanel(clinic::Clinic& clinic, QWidget* parent = nullptr);

    /// Looks for the files again; returns how many wait.
    int refresh();
    /// Imports every selected log that can be (all of them when none is selected), and says what each gave.
    void import_selected();

    QTableView* table() const { return table_; }
    WaitingRunLogModel* model() const { return model_; }
    QPushButton* import_button() const { return import_; }
    QPushButton* look_again_button() const { return look_again_; }
    QLabel* summary() const { return summary_; }
    QLabel* message() const { return message_; }

  signals:
    /// How many logs wait, each time they are looked for.
    void waiting_changed(int count);

  protected:
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

  private:
    void retranslate();
    void show_summary();

    clinic::Clinic& clinic_;
    WaitingRunLogModel* model_;
    QTableView* table_;
    QLabel* summary_;
    QPushButton* import_;
    QPushButton* look_again_;
    QLabel* message_;
    WordedLabel message_words_;
};

}  // namespace talus::ui
