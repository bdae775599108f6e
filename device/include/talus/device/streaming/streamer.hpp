#pragma once
// Plays a validated trajectory to a driver at the plan's rate on its own thread, and logs everything.
//
//   connect -> (reset an old fault) -> home, unless the device is already homed -> lead-in glide -> play
//   -> completed
//   pause: the playback slows to a hold along the plan's path (smoothstep of the rate); resume speeds back up
//   set_speed (the live speed override, 25-100 %): the playback rate moves to the new fraction of the plan's
//   speed along the same smoothstep, the path unchanged; every validated bound on speed holds a fortiori,
//   the poses are the plan's, and a pause or resume goes from or back to the speed set
//   stop: slow to a hold, then glide to neutral; emergency_stop: halt at once, from any state
//   fault: the device halts (emergency stop) and the run ends; nothing is retried and nothing resumes
//
// A jog (jog.hpp) plays no trajectory: connect -> (hold a device emergency-stopped with no fault where it is,
// with protocol version 3; or reset and home when JogSettings allow it) -> jogging: every tick the setpoint
// is the held pose, or one step of the held jog control (check_step and the limiter's own checks asked
// first: a step either would refuse is not made, and the pose held, saying why); a control not said again
// within hold_timeout stops, as releasing it does. stop() ends the jog where the platform is (a version 3
// device is told to hold there); pause, resume and set_speed do nothing. Setpoints are untimed (S frames)
// whatever the version: a jog's next step is not known a lead ahead.
//
// With a version 2 device (device/PROTOCOL.md) the motion is queued on the device's clock queue_lead_s
// ahead: each tick computes the setpoints up to that far ahead (after a late tick, all it missed), stamped
// with the host's estimate of the device's time (ClockSync); a pause or a stop discards the queued future
// (a cut) and computes the deceleration from the cut on; the plan's last setpoint is marked as the end of
// the motion. A setpoint is logged when its time comes, so the log holds what the device was told to
// execute, and each answer is measured against where the queue had the legs at the device's time stamp.
//
// Faults: a setpoint the safety limiter refuses; no answer for longer than the watchdog bound, or a frame
// left unanswered longer than that (whatever else the device sends); feedback that answers a setpoint later
// than that bound; an acknowledgement of a frame never sent, or answers out of order; a flood; latched
// fault bits in any state, or the device halting itself; a measured length further from its setpoint than
// tracking_error_max_m (a stalled actuator, a drifting sensor) or outside any stroke; the device's clock
// running backwards or jumping ahead of the host's; a broken or garbled link; the device refusing a frame.
// Only feedback that answers a frame the host sent and had not had answered counts (Driver::poll_feedback);
// see device/PROTOCOL.md for what the host accepts and docs/device-safety.md for the bounds.
//
// Every run ends within a bound whatever the device does: at the plan's end, once the last setpoints are
// answered, or at the latest the watchdog bound after they were sent (a fault); on stop, after the ramp to a
// hold (ramp_s) and the glide to neutral, with no wait for the device; on an emergency stop or a fault, at
// once (plus a drain of at most 50 ms for answers already on their way).
//
// Every setpoint is pushed to the RunLog as a LoggedSample (sequence 0, 1, 2, ... in the run; t_s is run
// time), every feedback as the Measurement of the setpoint it answers, every state change as a RunEvent.
// The log never blocks, so neither does the streamer; a log that reports an error stops the run.
//
// Threads: construct, start() and command from any one thread (a GUI thread, say); none of the commands
// blocks except wait(). Callbacks run on the streamer's thread: a Qt GUI forwards them with
// QMetaObject::invokeMethod(receiver, ..., Qt::QueuedConnection). The driver is used only by the streamer's
// thread from start() to the end of the run (it connects and disconnects there).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "talus/device/drivers/driver.hpp"
#include "talus/device/safety/watchdog.hpp"
#include "talus/device/streaming/jog.hpp"
#include "talus/device/streaming/run_log.hpp"
#include "talus/device/streaming/streamer_state.hpp"
#include "talus/sessions/run_outcome.hpp"
#include "talus/sessions/trajectory.hpp"

class QThread;

namespace talus::device {

struct StreamerOptions {
    /// Session seconds per wall second: 1 for a patient, more to play a session faster in tests.
    double time_scale = 1.0;
    /// Wall-clock bound on silence from the device, on how long any frame may wait for its answer, and on
    /// how late a setpoint's feedback may come.
    std::chrono::milliseconds watchdog_bound{Watchdog::kDefaultBound};
    /// How long a pause takes to come to a hold, and a resume to get back up to speed (session seconds).
    double ramp_s = 0.6;
    /// A measured length this far from its setpoint is a fault: the bound for a slow device. A drive at its
    /// top speed lags its command by up to tracking_lag_s, so a faster device's bound is its speed (the
    /// strictest of the device's and the profile's) times that, when more (StreamProgress::tracking_bound_m).
    double tracking_error_max_m = 0.003;
    double tracking_lag_s = 0.03;
    double homing_timeout_s = 60.0;
    /// A device that answers the first heartbeat ready (homed, holding, no latched fault) keeps the home it
    /// has: the homing move is only made when the device is idle, halted or faulted, or when this is set.
    /// Ready survives a disconnect (the host timeout only halts a device that is homing or moving), so a
    /// clinician who homed the platform before the patient's foot went on does not see it home again.
    bool home_even_when_ready = false;
    /// The glides the streamer makes up (lead-in, stop to neutral) stay under this fraction of the
    /// actuator speed limit and under the plan's transition speed.
    double glide_speed_fraction = 0.5;
    double glide_angular_speed_deg_s = 10.0;
    /// How often on_progress is called (wall time).
    std::chrono::milliseconds progress_interval{100};
    /// How long before each tick's deadline the pacing thread stops sleeping and polls the clock (see
    /// Pacer): it trades that much CPU per tick for wake-ups that are not late by the kernel's timer slack
    /// and an idle core's wake-up time. Zero sleeps to the deadline.
    std::chrono::microseconds spin_margin{200};
    /// Protocol version 2: how far ahead of the device's clock setpoints are queued (session seconds). A
    /// host stall shorter than this never reaches the motors; longer, the device's queue runs dry and it
    /// decelerates to a hold with a fault. Shortened to what the device's queue holds.
    double queue_lead_s = 0.1;
    /// The highest rate the streamer plays, whatever the device accepts.
    double max_rate_hz = 500.0;
    /// SCHED_FIFO priority asked for the streamer's thread, so that compilers and GUIs on the same cores
    /// cannot delay a setpoint; when the system does not permit it (no CAP_SYS_NICE or rtprio limit) the
    /// run goes on with the default scheduler and says so in its events. 0: do not ask.
    int realtime_priority = 40;
    /// The live speed override the run starts at: a fraction of the plan's speed, kMinSpeedFraction to 1.
    double speed_fraction = 1.0;
};

/// The live speed override's bounds: slower than a quarter of the plan turns a passive-motion exercise into
/// a hold, and faster than the plan was never validated.
inline constexpr double kMinSpeedFraction = 0.25;
inline constexpr double kMaxSpeedFraction = 1.0;
/// True for a finite fraction within [kMinSpeedFraction, kMaxSpeedFraction].
bool is_valid_speed_fraction(double fraction);

struct StreamProgress {
    StreamerState state = StreamerState::kIdle;
    double run_time_s = 0.0;   // session time since start()
    double plan_time_s = 0.0;  // how far into the plan the playback is
    double plan_duration_s = 0.0;
    double fraction() const { return plan_duration_s > 0.0 ? plan_time_s / plan_duration_s : 0.0; }
    int exercise_index = 0;
    int repetition = -1;
    std::int64_t setpoints_sent = 0;
    std::int64_t feedback_received = 0;
    std::int64_t ticks_skipped = 0;  // deadlines the thread woke too late for
    /// The last setpoint sent: a plan sample, or a point of a glide the streamer made up (lead-in, stop).
    std::optional<sessions::TrajectorySample> commanded;
    std::optional<kinematics::LegLengths> measured_m;
    /// The platform's pose solved from measured_m (forward kinematics); empty when it did not converge.
    std::optional<kinematics::Angles> measured_angles_rad;
    /// Wall-clock lateness of the tick deadlines (how late the thread woke): the pacing jitter.
    double max_lateness_ms = 0.0;
    /// What the device sent that the host did not believe or could not use (device/PROTOCOL.md).
    std::int64_t stale_answers = 0;         // acknowledged a frame already answered, or none pending
    std::int64_t corrupted_lines = 0;       // not a frame (checksum, format, too long)
    std::int64_t excess_lines = 0;          // beyond what the host's frames explain, dropped unread
    std::int64_t excused_answers = 0;       // never came, a corrupted line in their place
    std::int64_t unposed_measurements = 0;  // forward kinematics found no pose (logged without one)
    /// The live speed override in force (what the playback runs at, or ramps to): a fraction of the plan's.
    double speed_fraction = 1.0;
    /// The tracking bound in force, known from connect on (StreamerOptions::tracking_lag_s).
    double tracking_bound_m = 0.0;
    /// A jog: the control held now, and why the last step asked for was not made (empty once one is).
    std::optional<JogMove> jog_move;
    std::optional<std::string> jog_held_because;
};

struct StreamOutcome {
    sessions::RunOutcome outcome = sessions::RunOutcome::kCompleted;
    std::string reason;  // why it ended when it did not complete; empty when it did
    StreamProgress progress;
    /// A device fault as data, the args of its device_fault event (sessions/run_event_code.hpp: its cause
    /// and the cause's numbers), so that the clinician reads it in their language; empty otherwise.
    sessions::EventArgs fault;
};

struct StreamerCallbacks {
    std::function<void(const StreamProgress&)> on_progress;
    std::function<void(StreamerState state, const std::string& why)> on_state;
    std::function<void(const StreamOutcome&)> on_finished;
};

class Streamer {
  public:
    /// The trajectory must be the validated one (sessions::validate_trajectory); it is copied. The driver
    /// and the log must outlive the streamer.
    Streamer(Driver& driver, sessions::Trajectory trajectory, RunLog& log, StreamerOptions options = {},
             StreamerCallbacks callbacks = {});
    /// A jog (see above): no trajectory; options apply as to a plan (watchdog, tracking, homing timeout).
    Streamer(Driver& driver, JogSettings jog, RunLog& log, StreamerOptions options = {},
             StreamerCallbacks callbacks = {});
    /// A streamer destroyed while running halts the device (emergency stop) and waits for its thread.
    ~Streamer();
    Streamer(const Streamer&) = delete;
    Streamer& operator=(const Streamer&) = delete;

    /// Starts the thread; returns at once. Once only.
    void start();
    void pause();
    void resume();
    void stop();
    /// Who halts: the clinician (a button, a key), or the program itself (closing, or a streamer destroyed
    /// while it runs), which the run's events then say.
    enum class StopBy { kUser, kProgram };
    void emergency_stop(StopBy by = StopBy::kUser);
    /// The live speed override: the playback moves smoothly to `fraction` of the plan's speed (and resumes
    /// to it after a pause). Returns false, changing nothing, when the fraction is not valid
    /// (is_valid_speed_fraction). Takes effect from just ahead of where the device is, even with a queue.
    bool set_speed(double fraction);
    /// A jog: the control `move` is held (again); it moves until end_jog_move, another move, or
    /// hold_timeout without this being said again. Returns false, changing nothing, for an invalid move or a
    /// streamer that plays a plan.
    bool jog(const JogMove& move);
    /// A jog: the control is released; the platform holds where it is.
    void end_jog_move();

    StreamProgress progress() const;
    bool finished() const { return finished_.load(); }
    /// Blocks until the run has ended.
    StreamOutcome wait();

  private:
    class Run;
    void thread_main();

    Driver& driver_;
    sessions::Trajectory trajectory_;
    std::optional<JogSettings> jog_;
    RunLog& log_;
    StreamerOptions options_;
    StreamerCallbacks callbacks_;
    std::unique_ptr<Run> run_;
    std::unique_ptr<QThread> thread_;
    std::atomic<bool> finished_{false};
    mutable std::mutex mutex_;
    std::optional<StreamOutcome> outcome_;
};

}  // namespace talus::device
