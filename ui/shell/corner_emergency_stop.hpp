#pragma once
// Beside the tabs, on every screen, while the device can move (a run plays, or it homes): the emergency
// stop as a button. The Run screen's large one is out of sight on the other screens, and a clinician who
// looks at the replay or the composer during a run must still see it and reach it with one press; Space
// and Esc stop the device too (EmergencyStopKeys). Hidden while nothing can move.
#include <QPushButton>

namespace talus::clinic {
class RunService;
}

namespace talus::ui {

class CornerEmergencyStop : public QPushButton {
    Q_OBJECT
  public:
    explicit CornerEmergencyStop(clinic::RunService& runs, QWidget* parent = nullptr);

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void refresh();

    clinic::RunService& runs_;
};

}  // namespace talus::ui
