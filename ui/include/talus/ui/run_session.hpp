#pragma once
// One run of a plan on a device, as the run screen drives it: the plan validated again, the run opened in
// the store, the streamer playing it with every sample logged, and the run closed with its outcome, whatever
// ends it. Also the device's homing move on its own: the homed device is kept (disconnected, still homed)
// for the next run on the same device and profile, whose streamer then sees it ready and does not home it
// again. Everything the streamer reports arrives here on the GUI thread as signals.
#include <cstdint>
#include <memory>
#include <optional>

#include <QObject>
#include <QString>
#include <QTimer>

#include "talus/device/driver.hpp"
#include "talus/device/streamer.hpp"
#include "talus/kinematics/device_profile.hpp"
#include "talus/sessions/patient.hpp"
#include "talus/sessions/plan_validation.hpp"
#include "talus/sessions/run_recorder.hpp"
#include "talus/sessions/session_plan.hpp"
#include "talus/sessions/session_store.hpp"
#include "talus/sessions/trajectory.hpp"

Q_DECLARE_METATYPE(talus::device::StreamerState)

namespace talus::ui {

struct RunSetup {
    sessions::SessionStore* store = nullptr;
    sessions::Patient patient;
    sessions::SessionPlan plan;
    std::optional<std::int64_t> plan_id;
    kinematics::DeviceProfile profile;
    sessions::ValidationOptions validation;
    QString device = QStringLiteral("sim");
    /// Session seconds per wall second (the simulated device only; tests play sessions faster).
    double time_scale = 1.0;
};

/// How a run ended, in the words the run screen shows, and the facts those words are made from (so that
/// they can be said again in another language: see ending_what_happened() in run_wording.hpp).
struct RunEnding {
    std::int64_t run_id = 0;
    sessions::RunOutcome outcome = sessions::RunOutcome::kCompleted;
    QString what_happened;
    QString what_was_kept;
    std::int64_t samples_kept = 0;
    /// Where in the plan it ended.
    double plan_time_s = 0.0;
    /// The device's own words for a fault (empty otherwise).
    QString fault_reason;
    /// Why the log is incomplete (empty when everything was written).
    QString log_problem;
};

class RunSession : public QObject {
    Q_OBJECT
  public:
    explicit RunSession(QObject* parent = nullptr);
    /// A session destroyed while the device moves halts it first.
    ~RunSession() override;

    /// Validates the plan for this patient and device, opens the run in the store and starts streaming.
    /// Returns why it did not start (nothing moved then), or an empty string.
    QString start(const RunSetup& setup);
    /// Connects and homes the device on its own; homed() or home_failed() follows.
    QString home(const QString& device, const kinematics::DeviceProfile& profile, double time_scale = 1.0);
    void pause();
    void resume();
    void stop();
    /// Halts at once, whatever is going on; safe to call at any time.
    void emergency_stop();

    bool running() const { return streamer_ != nullptr; }
    bool homing() const { return homing_timer_.isActive(); }
    /// Whether anything can be moving now (a run or a homing move).
    bool device_active() const { return running() || homing(); }
    std::optional<device::StreamProgress> progress() const;
    /// The plan being played, as it was when the run started.
    const sessions::SessionPlan& plan() const { return plan_; }
    std::optional<std::int64_t> run_id() const { return run_id_; }
    device::StreamerState state() const { return state_; }

  signals:
    void state_changed(talus::device::StreamerState state, const QString& why);
    void finished(const talus::ui::RunEnding& ending);
    void homed(const QString& firmware);
    void home_failed(const QString& why);

  private:
    void on_finished(const device::StreamOutcome& outcome);
    void poll_homing();
    void end_homing(const QString& failure);

    /// The driver for `device` and `profile`: the homed one when it was made for them, a new one otherwise.
    std::unique_ptr<device::Driver> driver_for(const QString& device,
                                               const kinematics::DeviceProfile& profile, double time_scale);

    std::unique_ptr<device::Driver> driver_;
    /// What the kept driver was made for (device, profile as JSON, time scale); empty when none is kept.
    QString driver_made_for_;
    std::unique_ptr<sessions::RunRecorder> recorder_;
    std::unique_ptr<device::Streamer> streamer_;
    sessions::SessionPlan plan_;
    std::optional<std::int64_t> run_id_;
    device::StreamerState state_ = device::StreamerState::kIdle;
    QTimer homing_timer_;
    double homing_started_s_ = 0.0;
    double homing_time_scale_ = 1.0;
};

}  // namespace talus::ui

Q_DECLARE_METATYPE(talus::ui::RunEnding)
