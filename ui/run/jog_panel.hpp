#pragma once
// Jogging and the range of motion measured on the device, on the Run screen. Jog starts a jog for the
// patient and the foot confirmed above (clinic::RunService::start_jog); while it runs, a hold button per
// direction turns the foot that way at the jog speed for as long as it is held (the arrow keys and Page
// Up / Page Down too: see key_bindings), letting go holds at once; Mark (Ctrl+M) takes the foot's measured
// angle as where the patient says stop, for the direction of the axis last jogged on the side of neutral
// the foot is on (so that easing back after an overshoot still marks the direction being measured), and
// Save as assessment records the marks as the patient's assessment, source device. Service shows a hold
// button per actuator in place of the directions. The Run screen's Stop ends the jog, and the
// emergency stop halts it like any run; after an emergency stop, once acknowledged, Jog is the way back from
// where the foot stopped (a device that cannot hold in place needs "Home first", the foot off).
#include <array>
#include <functional>
#include <optional>

#include <QGroupBox>

#include "common/wording.hpp"
#include "talus/clinic/jog_direction.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QStackedWidget;
class QTimer;
class QWidget;

namespace talus::clinic {
class Clinic;
class RunService;
}  // namespace talus::clinic

namespace talus::ui {

class JogPanel : public QGroupBox {
    Q_OBJECT
  public:
    /// How often a held control is said again (the streamer lets it go after 300 ms without).
    static constexpr int kRepeatMs = 100;

    JogPanel(clinic::Clinic& clinic, clinic::RunService& runs, QWidget* parent = nullptr);
    ~JogPanel() override;

    /// Jog before a jog, End jog during one.
    QPushButton* jog_button() const { return jog_; }
    QDoubleSpinBox* speed_box() const { return speed_; }
    QCheckBox* home_first_box() const { return home_first_; }
    QPushButton* direction_button(clinic::JogDirection direction) const;
    QPushButton* mark_button() const { return mark_; }
    /// The mark taken in a direction: "12.3°", or "—".
    QLabel* mark_label(clinic::JogDirection direction) const;
    QPushButton* save_button() const { return save_; }
    QCheckBox* service_box() const { return service_; }
    /// leg 0..2, direction +1 (longer) or -1 (shorter).
    QPushButton* actuator_button(int leg, int direction) const;
    QLabel* status_label() const { return status_; }

    /// The buttons follow the run service (called by the run screen with its own).
    void update_buttons();
    /// A jog ended: a held control is let go, the marks stay for Save.
    void jog_ended();
    /// What the screen says after a refusal to start, or any other word for the panel's status line.
    void show_status(Wording wording);

  signals:
    /// The clinician pressed Jog: the run screen starts it with its device and foot.
    void jog_requested(double speed_deg_s, bool home_when_needed);

  protected:
    void changeEvent(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    struct DirectionRow {
        QPushButton* hold = nullptr;
        QLabel* marked = nullptr;
    };
    void retranslate();
    QWidget* build_directions();
    QWidget* build_service();
    /// Starts saying `say` every kRepeatMs (and once now) until release().
    void hold(std::function<bool()> say);
    void release();
    void hold_direction(clinic::JogDirection direction);
    void mark(clinic::JogDirection direction);
    /// Mark: the direction of the axis last jogged on the side of neutral the foot is on now.
    void mark_where_the_foot_is();
    void save();
    void show_marks();
    /// The held words of the jog (RunService::jog_held_words), while a control is held.
    void show_held();
    std::optional<clinic::JogDirection> direction_for_key(int key) const;

    clinic::Clinic& clinic_;
    clinic::RunService& runs_;
    QPushButton* jog_;
    QDoubleSpinBox* speed_;
    QCheckBox* home_first_;
    std::array<DirectionRow, clinic::kJogDirections.size()> rows_{};
    QPushButton* mark_;
    QPushButton* save_;
    QCheckBox* service_;
    QStackedWidget* pads_;
    std::array<QPushButton*, 6> actuators_{};
    QLabel* status_;
    WordedLabel status_words_;
    QTimer* repeat_;
    std::function<bool()> held_;
    std::optional<clinic::JogDirection> last_direction_;
};

}  // namespace talus::ui
