#pragma once
// Running a plan: choose the device (the simulated platform by default, or a serial port), home, start,
// pause, resume, stop, and a large emergency stop (Space and Esc trigger it too, from anywhere in the
// console: see EmergencyStopKeys, which the main window owns). Live: the commanded and measured pose in
// 3D, the exercise and repetition, the time left and a plot of the leg lengths. A fault is a banner that
// says what happened and what was kept; after an emergency stop or a fault, Home and Start wait until the
// clinician has checked the patient and pressed Acknowledge (AcknowledgePanel). Start also waits for the
// pre-session checklist (PreSessionChecklistPanel); during the run the Pain button holds the platform and
// logs the pose, and the pain after the run is asked when it ends (PainPanel). The measured pose is shown as
// measured only while the device reports it (clinic::MeasuredPose); otherwise it is given as stale or
// unknown. No text widens the window: long lines wrap, with the whole text in a tooltip, and the emergency
// stop keeps one size at every width. Nothing moves it either: it sits in the top row, and the banner and
// the acknowledge panel appear below it in a body that scrolls rather than grow the window. The run itself,
// and its log, are the clinic's RunService's: this screen asks it to move and shows what it reports.
#include <optional>

#include <QWidget>

#include "common/wording.hpp"
#include "talus/clinic/device_setup.hpp"
#include "talus/clinic/pre_session_checklist.hpp"
#include "talus/clinic/run_ending.hpp"
#include "talus/device/streaming/streamer_state.hpp"
#include "talus/kinematics/foot_side.hpp"
#include "talus/sessions/run_record.hpp"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QTimer;

namespace talus::device {
struct StreamProgress;
}  // namespace talus::device
namespace talus::clinic {
class Clinic;
class PlanDocument;
class RunService;
struct RunRefusal;
}  // namespace talus::clinic

namespace talus::ui {

class AcknowledgePanel;
class ElidedLabel;
class FaultBanner;
class JogPanel;
class PainPanel;
class PreSessionChecklistPanel;
class LegLengthChart;
class PlatformView;
class SpeedControl;

class RunScreen : public QWidget {
    Q_OBJECT
  public:
    RunScreen(clinic::Clinic& clinic, clinic::RunService& runs, QWidget* parent = nullptr);

    FaultBanner* banner() const { return banner_; }
    AcknowledgePanel* acknowledge_panel() const { return acknowledge_; }
    /// Strapped, limits confirmed today, pain before: Start stays off until it is complete.
    PreSessionChecklistPanel* checklist_panel() const { return checklist_; }
    /// The Pain button, the rating it asks, and the pain after the run.
    PainPanel* pain_panel() const { return pain_panel_; }
    /// Jogging and the range measured on the device.
    JogPanel* jog_panel() const { return jog_panel_; }
    QComboBox* device_box() const { return device_; }
    /// The foot on the platform, confirmed before Start: "Choose…", left, right.
    QComboBox* foot_box() const { return foot_; }
    /// The foot chosen in foot_box(); none until the clinician confirms one (the patient's injured side is
    /// preselected when recorded).
    std::optional<kinematics::FootSide> chosen_foot() const;
    QPushButton* home_button() const { return home_; }
    QPushButton* start_button() const { return start_; }
    QPushButton* pause_button() const { return pause_; }
    QPushButton* resume_button() const { return resume_; }
    QPushButton* stop_button() const { return stop_; }
    QPushButton* emergency_stop_button() const { return emergency_stop_; }
    /// The live speed override: the start value before a run, the run's speed during one.
    SpeedControl* speed_control() const { return speed_; }
    QLabel* state_label() const { return state_; }
    QLabel* exercise_label() const { return exercise_; }
    QLabel* time_left_label() const { return time_left_; }
    QLabel* repetition_label() const { return repetition_; }
    PlatformView* view() const { return view_; }
    LegLengthChart* live_chart() const { return chart_; }
    /// Below the controls: the banner, the acknowledge panel, the checklist, pain and jog panels and the live
    /// view, scrolled when they need more height than the screen has.
    QScrollArea* body() const { return body_; }
    /// The composer's plan: when it has the run plan's name but not its content (edits not yet handed to
    /// the run), the screen says so, so that nobody runs the old version believing it is the new one.
    void watch_composer(const clinic::PlanDocument& document);
    /// Shown while the composer's plan of the same name differs from the run plan.
    QLabel* composer_differs_label() const { return composer_differs_; }
    /// Session seconds per wall second for the simulated device (tests play sessions faster).
    void set_time_scale(double time_scale) { time_scale_ = time_scale; }
    /// The device text as chosen: "sim" or "serial:PATH".
    QString device_choice() const;
    /// The chosen device with the clinic's profile and this screen's time scale.
    clinic::DeviceSetup device_setup() const;
    /// Answers the pre-session checklist as given, as a clinician's clicks would (for the demo clinic,
    /// which has nobody at the platform to ask).
    void answer_checklist(const clinic::PreSessionChecklist& answers);

  protected:
    void changeEvent(QEvent* event) override;

  private:
    /// Sets every text of the screen in the current language; a run in progress is not touched.
    void retranslate();
    QWidget* build_controls();
    void start_run();
    /// Jog pressed: a jog for the patient and the foot confirmed, on the chosen device.
    void start_jog(double speed_deg_s, bool home_when_needed);
    /// Start (a run or a jog) was refused: the banner says why, the state says "Not started".
    void show_refusal(const clinic::RunRefusal& refused);
    /// A run or a jog streams: its live traces start afresh.
    void show_streaming_began();
    /// Why a run or a jog cannot start before anything is asked of the run service (no patient, no
    /// database, no foot confirmed); false when it can.
    bool refuse_before_asking(bool needs_plan);
    void show_plan();
    void show_composer_difference();
    /// The patient's injured side preselected in foot_box(), or "Choose…" when none is recorded.
    void preselect_foot();
    void show_foot();
    /// The clinic's run block in the banner, Home and Start off while it stands.
    void show_run_block();
    void show_state(device::StreamerState state, const QString& why);
    /// While a run logs: what of its log waits for the database, when that is worth a clinician's eye.
    void show_log_backlog();
    void show_ending(const clinic::RunEnding& ending);
    void show_live();
    /// show_live() for a jog: no exercise, repetition or time left, but what the jog does.
    void show_jog_live(const device::StreamProgress& progress);
    /// Another profile is in use: a home made with the old one is not kept, and one under which no plan
    /// can run says so.
    void show_profile_change();
    /// Each actuator's way home while the device homes (Home).
    void show_homing();
    /// The device's last report as measured, stale or unknown (clinic::MeasuredPose).
    void show_measurement();
    /// The run service's latch: the acknowledge panel while it stands.
    void show_latch();
    /// One size at every width, from the text in the current language (it never shrinks to fit).
    void size_emergency_stop();
    void refresh_ports();
    void update_buttons();
    static QString outcome_state_text(sessions::RunOutcome outcome);
    /// The state before any device answered: nothing is connected yet, so nothing is "Ready".
    static QString not_connected_text();
    /// "Exercise 2 of 5: ..." for the plan being run.
    QString exercise_text(int exercise) const;

    clinic::Clinic& clinic_;
    clinic::RunService& runs_;
    double time_scale_ = 1.0;
    QTimer* live_timer_;
    FaultBanner* banner_;
    AcknowledgePanel* acknowledge_;
    PreSessionChecklistPanel* checklist_;
    PainPanel* pain_panel_;
    JogPanel* jog_panel_;
    QComboBox* device_;
    QLabel* device_label_;
    QComboBox* foot_;
    QLabel* foot_label_;
    QPushButton* find_ports_;
    SpeedControl* speed_;
    const clinic::PlanDocument* composer_ = nullptr;
    QLabel* composer_differs_;
    ElidedLabel* patient_;
    QLabel* plan_;
    QPushButton* home_;
    QPushButton* start_;
    QPushButton* pause_;
    QPushButton* resume_;
    QPushButton* stop_;
    QPushButton* emergency_stop_;
    QLabel* state_;
    QLabel* exercise_;
    QLabel* repetition_;
    QLabel* time_left_;
    WordedLabel state_words_;
    WordedLabel exercise_words_;
    WordedLabel repetition_words_;
    WordedLabel time_left_words_;
    QProgressBar* progress_;
    /// The banner says what of the log waits for the database (show_log_backlog), not something else.
    bool showing_log_backlog_ = false;
    QScrollArea* body_;
    PlatformView* view_;
    LegLengthChart* chart_;
    bool showing_run_block_ = false;
    /// The banner shows why the last Start was refused (cleared by a start, hidden by a profile change).
    bool showing_refusal_ = false;
};

}  // namespace talus::ui
