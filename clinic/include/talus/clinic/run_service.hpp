#pragma once
// The device and the run on it, for the console and talus-cli alike: a plan validated again for this
// patient and this device, the run opened in the store (sessions::RunRecorder), the streamer set up from
// the plan (streamer_options_for) and playing it with every sample logged, the run closed with its outcome
// whatever ends it. Also the device's homing move on its own: the homed driver is kept (disconnected, still
// homed) for the next run on the same device setup, whose streamer then finds it ready and does not home
// it again.
//
// While anything can move (a run, a homing move) the clinic's database and device profile must stay as
// they are: the run logs into that database and the streamer moves that geometry. The Clinic asks
// why_clinic_must_wait() before it changes either.
//
// An emergency stop or a fault latches (StopLatch): Home and Start are refused, saying why, until
// acknowledge() says the patient has been checked. The device's last report is kept with whether it is still
// fresh (measured_pose()), so that nobody shows a halted pose as where a homed platform is.
//
// Pain: report_pain() is the Pain button. It pauses the run (the streamer's deceleration to a hold) and
// logs where the platform was, in the foot's clinical angles; rate_pain() records the rating the clinician
// then asks for, and stops the run when it reaches the patient's stop rule, saying so in the run's events.
// The checklist's pain before is the run's, and the console asks the pain after when the run ends.
//
// Jogging (run_service_jog.cpp): start_jog() plays a jog (device/streaming/jog.hpp) on the same driver, with
// the same latch, emergency stop and log as a run (a run of kind jog in the store); jog() is a held control,
// said again while it is held; every step keeps to jog_step_check.hpp. After an emergency stop, once it is
// acknowledged, a jog brings the foot back from where it stopped (a version 3 device holds in place; older
// ones need a reset and a homing move, which a jog makes only when asked to, the foot off). mark_range()
// takes the measured pose where the patient says stop; save_range_measurement() records the marks as the
// patient's assessment, source device.
//
// Everything the streamer reports arrives here on the thread the service lives on, as signals; that thread
// needs an event loop (the console's, or QCoreApplication::processEvents() in talus-cli's wait).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QString>
#include <QTimer>

#include "talus/clinic/device_setup.hpp"
#include "talus/clinic/homing_watch.hpp"
#include "talus/clinic/jog_direction.hpp"
#include "talus/clinic/jog_request.hpp"
#include "talus/clinic/log_backlog.hpp"
#include "talus/clinic/measured_pose.hpp"
#include "talus/clinic/measurement_watch.hpp"
#include "talus/clinic/range_measurement.hpp"
#include "talus/clinic/run_ending.hpp"
#include "talus/clinic/run_refusal.hpp"
#include "talus/clinic/run_request.hpp"
#include "talus/clinic/stop_latch.hpp"
#include "talus/clinic/store_run_log.hpp"
#include "talus/device/drivers/driver.hpp"
#include "talus/device/streaming/measured_poses.hpp"
#include "talus/device/streaming/streamer.hpp"
#include "talus/sessions/run_recorder.hpp"
#include "talus/sessions/session_plan.hpp"
#include "talus/sessions/session_store.hpp"

Q_DECLARE_METATYPE(talus::device::StreamerState)
Q_DECLARE_METATYPE(talus::sessions::PainEvent)

namespace talus::clinic {

/// What a pain rating did (rate_pain).
struct PainRated {
    /// The rating reached the patient's stop rule during the run, which is now stopping.
    bool stops_session = false;
    std::optional<int> stop_rule;
};

/// The run being played, or the last one played (until the next starts).
struct RunInfo {
    std::int64_t run_id = 0;
    /// As it was when the run started, for the patient it runs for.
    sessions::SessionPlan plan;
    /// The driver's name: "sim", "serial:/dev/ttyUSB0".
    std::string device;
    double duration_s = 0.0;
    double rate_hz = 0.0;
    /// A jog, not a plan (plan is then empty but for its name).
    bool jog = false;
};

class RunService : public QObject {
    Q_OBJECT
  public:
    explicit RunService(QObject* parent = nullptr);
    /// A service destroyed while the device moves halts it first, and closes the run with that outcome
    /// (shut_down()).
    ~RunService() override;

    /// Halts a device that moves or homes and closes the run in its store with that outcome, now. An owner
    /// whose store dies before this service calls it first, so the run is closed while its store still lives.
    void shut_down();

    /// Makes the driver for `setup`, or keeps the one it has when that was made for the same setup (a homed
    /// device stays homed). Nothing is connected yet. Returns the device layer's own words when the choice
    /// cannot be used, or an empty string.
    QString use_device(const DeviceSetup& setup);

    /// Validates the plan for this patient (their latest pain-free range in `store`) and device, opens the
    /// run in `store` and starts streaming. Nothing moves and nothing is recorded when it refuses.
    /// `notes` are logged as the run's first events: what changed before it that its log should tell, such
    /// as a looser device profile confirmed since the last run.
    std::optional<RunRefusal> start(sessions::SessionStore& store, const RunRequest& request,
                                    const std::vector<sessions::RunEvent>& notes = {});
    /// Connects and homes the device on its own; homed() or home_failed() follows. Returns why it did not
    /// start (also while a stop is latched), or an empty string.
    QString home(const DeviceSetup& setup);
    void pause();
    void resume();
    void stop();
    /// The live speed override: the run playing goes on along the plan's path at `percent` of the plan's
    /// speed (25 to 100), reached smoothly; the run's events record it. Returns why it did not (no run
    /// playing, a percentage out of range), or an empty string.
    QString set_speed(int percent);
    /// The speed last asked for, in percent of the plan's (at start or by set_speed). The streamer applies it
    /// at its next tick; what it plays at now is progress()->speed_fraction.
    int speed_percent() const;
    /// The Pain button: pauses the run and logs a pain event with the latest commanded and measured pose.
    /// Nothing (and nothing logged) when no run plays; the store's words when the event could not be
    /// written (the run is paused anyway).
    std::optional<sessions::PainEvent> report_pain(QString* problem = nullptr);
    /// Records the rating (0..10) of a pain event of `store`'s; during its run, a rating that reaches the
    /// patient's stop rule stops the run and the events say so. Throws StoreError naming what is wrong.
    PainRated rate_pain(sessions::SessionStore& store, std::int64_t pain_event_id, int rating);
    /// Halts at once, whatever is going on; safe to call at any time. A run or a homing move it halts
    /// leaves a latch.
    void emergency_stop();

    /// Starts a jog for this patient on this device, logged in `store` as a run of kind jog. Refused, with
    /// nothing moved or recorded, like start() (busy, latched, device, log) and for a speed out of range.
    std::optional<RunRefusal> start_jog(sessions::SessionStore& store, const JogRequest& request);
    /// A jog is playing (connecting to it included).
    bool jogging() const { return running() && jog_request_ && latest_run_ && latest_run_->jog; }
    /// The jog playing or last played.
    const std::optional<JogRequest>& jog_request() const { return jog_request_; }
    /// Holds a jog control: the foot turns that way until end_jog_move() or another control, or until it is
    /// not said again within the hold timeout (300 ms: the console says it every 100 ms while held). False
    /// when no jog plays.
    bool jog(JogDirection direction);
    /// Service: one actuator longer (+1) or shorter (-1), at the jog's actuator speed.
    bool jog_actuator(int leg, int direction);
    void end_jog_move();
    /// Why the jog holds where it is although a control is held, in the clinician's words; empty otherwise.
    QString jog_held_words() const;
    /// Marks the foot's measured angle as where the patient said stop in `direction`: during a jog, with a
    /// fresh measurement. Returns why not, or an empty string.
    QString mark_range(JogDirection direction);
    const RangeMeasurement& range_measurement() const { return range_; }
    void clear_range_measurement() { range_.clear(); }
    /// Records the marks as `patient`'s assessment in `store` (source device, the jog's speed and run, axes
    /// not measured kept from the latest assessment and said so in the notes), and clears them. Returns it,
    /// or nothing with why in *problem (marks missing or crossed, the store's words).
    std::optional<sessions::RomAssessment> save_range_measurement(sessions::SessionStore& store,
                                                                  const sessions::Patient& patient,
                                                                  const std::string& notes, QString* problem);

    /// What the last emergency stop or fault left, until acknowledged; nullopt when nothing is latched.
    const std::optional<StopLatch>& latch() const { return latch_; }
    bool awaiting_acknowledge() const { return latch_.has_value(); }
    /// The clinician has checked the patient (and the platform): Home and Start may be offered again.
    /// Does nothing when nothing is latched.
    void acknowledge();
    /// What the device last reported, and whether it is fresh now (see MeasurementWatch for the bound).
    MeasuredPose measured_pose() const;
    /// What of the log waits for the database now; none when no run or jog logs.
    std::optional<LogBacklog> log_backlog() const;

    bool running() const { return streamer_ != nullptr; }
    bool homing() const { return homing_timer_.isActive(); }
    /// Each leg's way home while a homing move of its own plays (home()); empty otherwise or before the
    /// device's first report.
    std::optional<std::array<HomingWatch::Leg, 3>> homing_legs() const;
    /// Whether anything can be moving now (a run or a homing move).
    bool device_active() const { return running() || homing(); }
    /// Why the clinic's database and device profile must not change now; empty when nothing can move.
    QString why_clinic_must_wait() const;

    std::optional<device::StreamProgress> progress() const;
    const std::optional<RunInfo>& latest_run() const { return latest_run_; }
    device::StreamerState state() const { return state_; }

  signals:
    void state_changed(talus::device::StreamerState state, const QString& why);
    void finished(const talus::clinic::RunEnding& ending);
    /// A homing move on its own began (home() accepted it); homed() or home_failed() follows.
    void homing_started();
    /// The Pain button was pressed during a run and its event logged.
    void pain_reported(const talus::sessions::PainEvent& event);
    void homed(const QString& firmware);
    void home_failed(const QString& why);
    /// A stop latched (before finished() or home_failed() says how it ended), or was acknowledged.
    void latch_changed();

  private:
    void on_finished(const device::StreamOutcome& outcome);
    void poll_homing();
    /// `failure` empty: homed. `cause` says what the failure latches.
    void end_homing(QString failure, StopLatch::Cause cause = StopLatch::Cause::kDeviceFault);
    void latch(StopLatch latched);
    /// Reads the streamer's progress for a new measurement (every kMeasurementPollMs during a run).
    void watch_run_measurement();
    /// Why Home or Start is refused while a stop is latched, in the clinician's words.
    QString latched_words() const;
    /// ": actuator 2 is 4.0 mm short of its home position" for every leg short of home; empty when none.
    QString legs_short_of_home_words() const;
    /// Forgets the driver (the device is then homed again by the next run's streamer).
    void drop_driver();
    /// Opens the run in the store and starts the streamer on it (start() and start_jog() alike).
    void begin_streaming(std::unique_ptr<device::Streamer> streamer);
    /// The refusals start() and start_jog() share: busy, latched.
    std::optional<RunRefusal> refuse_while_busy_or_latched() const;
    device::StreamerCallbacks callbacks();

    std::unique_ptr<device::Driver> driver_;
    /// What driver_ was made for.
    std::optional<DeviceSetup> driver_setup_;
    std::unique_ptr<sessions::RunRecorder> recorder_;
    /// The streamer's view of recorder_'s writer; made and dropped with it.
    std::unique_ptr<StoreRunLog> run_log_;
    std::unique_ptr<device::Streamer> streamer_;
    std::optional<RunInfo> latest_run_;
    /// The store the run logs into, while it plays (the clinic keeps its database while a run plays).
    sessions::SessionStore* run_store_ = nullptr;
    kinematics::FootSide run_side_ = kinematics::FootSide::kRight;
    std::optional<int> pain_stop_rule_;
    device::StreamerState state_ = device::StreamerState::kIdle;
    std::optional<StopLatch> latch_;
    MeasurementWatch measurement_;
    QTimer measurement_timer_;
    /// The streamer's feedback count at the last look: a new measurement when it grows.
    std::int64_t feedback_seen_ = 0;
    /// Solves the homing move's reports into poses (needs driver_'s mechanism; reset with the driver).
    std::optional<device::MeasuredPoses> homing_poses_;
    std::optional<HomingWatch> homing_watch_;
    QTimer homing_timer_;
    double homing_started_s_ = 0.0;
    double homing_time_scale_ = 1.0;
    /// The speed override last asked for (at start or since), in percent of the plan's.
    int latest_speed_percent_ = 100;
    std::optional<JogRequest> jog_request_;
    RangeMeasurement range_;
    /// The jog the marks were taken in.
    std::optional<std::int64_t> range_jog_run_id_;
};

}  // namespace talus::clinic
