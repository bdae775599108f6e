#pragma once
// The Settings screen's run logs that wait outside the database: what runs saved to recovery files while
// the database would not take their rows (a server away, a full disk, the console closed or killed during
// an outage), listed for the database open now and imported into their runs: by the console on its own
// when the database takes them (import_all_ready, which the main window calls), or on the clinician's word.
// Looked for again when the database changes, a run ends, the screen is shown, or on asking.
#include <filesystem>
#include <set>
#include <vector>

#include <QGroupBox>

#include "common/wording.hpp"
#include "talus/clinic/waiting_run_log.hpp"

class QLabel;
class QPushButton;
class QTableView;

namespace talus::clinic {
class Clinic;
}  // namespace talus::clinic

namespace talus::ui {

class WaitingRunLogModel;

class WaitingRunLogsPanel : public QGroupBox {
    Q_OBJECT
  public:
    explicit WaitingRunLogsPanel(clinic::Clinic& clinic, QWidget* parent = nullptr);

    /// Looks for the files again; returns how many wait.
    int refresh();
    /// Imports every selected log (all of them when none is selected), and says what each gave; not while the
    /// device can move (an import takes this thread, which reads the emergency stop's keys, for a while).
    void import_selected();
    /// Imports, without asking, every log that can be imported now (the console does so when its database is
    /// there and someone works on it: "the spool uploads when the server is back"); says what each gave when
    /// any was tried, and returns how many were imported. Nothing while the device can move.
    int import_all_ready();

    QTableView* table() const { return table_; }
    WaitingRunLogModel* model() const { return model_; }
    QPushButton* import_button() const { return import_; }
    QPushButton* look_again_button() const { return look_again_; }
    QLabel* summary() const { return summary_; }
    QLabel* message() const { return message_; }

  signals:
    /// How many logs wait for the clinician (not those a run on this computer still writes), each time they
    /// are looked for.
    void waiting_changed(int count);

  protected:
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

  private:
    void retranslate();
    void show_attempts(std::vector<clinic::RunLogImportAttempt> attempts);
    void show_summary();

    clinic::Clinic& clinic_;
    WaitingRunLogModel* model_;
    QTableView* table_;
    QLabel* summary_;
    QPushButton* import_;
    QPushButton* look_again_;
    QLabel* message_;
    WordedLabel message_words_;
    /// Files import_all_ready tried and the import refused: not tried again on their own.
    std::set<std::filesystem::path> refused_on_their_own_;
};

}  // namespace talus::ui
