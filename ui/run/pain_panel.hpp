#pragma once
// Pain during and after a run, on the Run screen: the Pain button (its key in common/key_bindings) brings
// the platform to a hold at once (the run's pause) and logs where it was (clinic::RunService::report_pain);
// the panel then asks the patient's rating, which the run service records and holds against the patient's
// stop rule (shown here; set on the Patients screen): a rating that reaches it stops the session. When the
// run ends the panel asks the pain after it; it can also be entered later (talus-cli patients pain).
#include <cstdint>
#include <optional>

#include <QFrame>

#include "common/wording.hpp"
#include "talus/clinic/run_ending.hpp"
#include "talus/sessions/pain_rating.hpp"

class QLabel;
class QPushButton;
class QSpinBox;

namespace talus::clinic {
class Clinic;
class RunService;
}  // namespace talus::clinic

namespace talus::ui {

class PainPanel : public QFrame {
    Q_OBJECT
  public:
    PainPanel(clinic::Clinic& clinic, clinic::RunService& runs, QWidget* parent = nullptr);

    QPushButton* pain_button() const { return pain_; }
    QSpinBox* rating_box() const { return rating_; }
    QPushButton* record_rating_button() const { return record_rating_; }
    QSpinBox* pain_after_box() const { return pain_after_; }
    QPushButton* record_after_button() const { return record_after_; }
    /// What the panel last said (the pose pressed at, a rating recorded, the stop).
    QLabel* status_label() const { return status_; }
    QLabel* rule_label() const { return rule_; }

    /// A run started: nothing to rate yet, no pain after asked.
    void run_started();
    /// The run ended: the pain after it is asked.
    void run_ended(const clinic::RunEnding& ending);
    /// The Pain button's state follows the run's (called by the run screen with its buttons).
    void update_buttons();

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void retranslate();
    void press_pain();
    void record_rating();
    void record_after();
    void show_rule();
    /// Another patient: what the panel said or still asks of the one before goes (unless their run plays).
    void patient_changed();

    clinic::Clinic& clinic_;
    clinic::RunService& runs_;
    QPushButton* pain_;
    QLabel* rule_;
    QLabel* status_;
    WordedLabel status_words_;
    QLabel* rating_label_;
    QSpinBox* rating_;
    QPushButton* record_rating_;
    QLabel* after_label_;
    QSpinBox* pain_after_;
    QPushButton* record_after_;
    /// The pain event waiting for its rating.
    std::optional<sessions::PainEvent> pressed_;
    /// The run whose pain after is asked.
    std::optional<std::int64_t> ended_run_;
};

}  // namespace talus::ui
