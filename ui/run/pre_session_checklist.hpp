#pragma once
// The pre-session checklist on the Run screen, before Start (clinic/pre_session_checklist.hpp): the foot on
// the platform is the screen's own foot choice, then the foot strapped, the pain-free limits confirmed
// today and the patient's pain now (NRS 0-10, "not rated" until given). The run screen keeps Start off
// until checklist() is complete, and this panel says what is still missing (reason_label()). The answers
// are the clinic's (clinic::Clinic::checklist_answers): this panel shows them and hands it each change, and
// the clinic clears them for another patient, another user and after each start.
#include <optional>

#include <QGroupBox>

#include "talus/clinic/pre_session_checklist.hpp"

class QCheckBox;
namespace talus::clinic {
class Clinic;
}
class QLabel;
class QSpinBox;

namespace talus::ui {

class PreSessionChecklistPanel : public QGroupBox {
    Q_OBJECT
  public:
    explicit PreSessionChecklistPanel(clinic::Clinic& clinic, QWidget* parent = nullptr);

    /// The answers, with the foot confirmed as the screen's foot choice says.
    clinic::PreSessionChecklist checklist(bool foot_confirmed) const;
    /// Says why Start is off (empty: it may start); the patient's stop rule is taken into account.
    void show_reason(bool foot_confirmed, const std::optional<int>& pain_stop_rule);
    /// While a run plays: its answers were taken, and the next run asks again.
    void show_run_in_progress();
    /// The answers as given, to the clinic (the foot is the screen's own choice and is not touched).
    void set_answers(const clinic::PreSessionChecklist& answers);

    QCheckBox* strapped_box() const { return strapped_; }
    QCheckBox* limits_box() const { return limits_; }
    /// -1 is "not rated".
    QSpinBox* pain_before_box() const { return pain_before_; }
    QLabel* reason_label() const { return reason_; }

  signals:
    void changed();

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void retranslate();
    /// The clinic's answers in the boxes.
    void show_answers();
    /// What the boxes say now, to the clinic.
    void hand_answers();

    clinic::Clinic& clinic_;
    QCheckBox* strapped_;
    QCheckBox* limits_;
    QLabel* pain_label_;
    QSpinBox* pain_before_;
    QLabel* reason_;
    bool foot_confirmed_ = false;
    std::optional<int> pain_stop_rule_;
    bool run_in_progress_ = false;
};

}  // namespace talus::ui
