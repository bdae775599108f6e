#include "talus/device/streaming/streamer.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>

#include <QThread>

#include "talus/device/drivers/device_error.hpp"
#include "talus/device/protocol/sequence_numbers.hpp"
#include "talus/device/safety/corrupted_lines.hpp"
#include "talus/device/safety/feedback_judge.hpp"
#include "talus/device/safety/halt_confirmation.hpp"
#include "talus/device/safety/motion_following.hpp"
#include "talus/device/safety/watchdog.hpp"
#include "talus/device/streaming/clock_sync.hpp"
#include "talus/device/streaming/glide.hpp"
#include "talus/device/streaming/measured_poses.hpp"
#include "talus/device/streaming/pacer.hpp"
#include "talus/device/streaming/rate_ramp.hpp"
#include "talus/device/streaming/trajectory_cursor.hpp"
#include "talus/kinematics/angles.hpp"
#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/forward_kinematics.hpp"
#include "talus/kinematics/inverse_kinematics_geometric.hpp"
#include "talus/sessions/run_event_code.hpp"
#include "text_format.hpp"

namespace talus::device {

namespace {

using Clock = std::chrono::steady_clock;
using sessions::EventKind;
using sessions::RunOutcome;
namespace event_code = sessions::event_code;

using detail::format;

double milliseconds(Clock::duration duration) {
    return std::chrono::duration<double, std::milli>(duration).count();
}

/// The run ends here; the reason travels up to the outcome.
struct RunEnded {
    RunOutcome outcome;
    std::string reason;
    sessions::EventArgs fault{};  // a device fault's cause and numbers (StreamOutcome::fault)
};

namespace fault_cause = sessions::event_code::fault_cause;

/// A fault's cause as its event's args, with the cause's own numbers.
sessions::EventArgs fault_args(std::string_view cause, sessions::EventArgs numbers = {}) {
    numbers["cause"] = std::string(cause);
    return numbers;
}

enum Command : unsigned { kPause = 1, kResume = 2, kStop = 4, kEmergencyStop = 8, kSpeed = 16 };

/// Warnings (a corrupted frame, a measurement with no pose) are events up to this many; the rest are counted
/// and summed up at the end, so a device that keeps sending garbage cannot fill the log.
constexpr int kMaxWarningEvents = 20;

// Protocol version 2.
/// A cut (pause, stop) leaves this much of the queued future, beyond two periods and the clock's
/// uncertainty, so that it reaches the device before the device gets there.
constexpr double kCutMargin_s = 0.004;
/// The schedule's offset from the host's clock follows the estimate at most this much faster (s per s) than
/// the estimated drift makes it move: smooth in time, so the estimate's noise never shows as a jerk. Capped
/// at 200 ppm alone, it fell behind any clock more than 200 ppm off, and a long session then faulted with
/// the host blamed for a queue it had not fed in time.
constexpr double kMaxOffsetSlew = 200e-6;
/// A device clock further than this from the host's (parts per million) is refused, naming its rate: no
/// crystal is that far off, and an oscillator that is should not time a patient's motion. Judged once the
/// clock's answers span kClockRateJudgedAfter_s, when a millisecond of jitter moves the estimate 100 ppm.
constexpr double kMaxClockDrift_ppm = 5000.0;
constexpr double kClockRateJudgedAfter_s = 10.0;
/// A window of the motion's check closes at this many tracking bounds of commanded travel (MotionFollowing).
constexpr double kWindowTrackingBounds = 4.0;
/// The schedule's offset is left alone while the estimate stays this close to it (or within twice its
/// uncertainty): the estimate's noise would otherwise show as a wobble in the motion's timing.
constexpr double kOffsetDeadband_s = 0.002;
constexpr double kMaxOffsetDeadband_s = 0.025;
/// What the queue invariants allow beyond the lead: the schedule's dead band (at most kMaxOffsetDeadband_s)
/// and the clock estimate's slack.
constexpr double kLeadSlack_s = 0.05;
/// How long a setpoint executed stays in the host's mirror of the queue (answers are matched to it).
constexpr double kScheduleHistory_s = 1.0;
/// How often the clock estimate is written to the run's events.
constexpr double kClockNoteInterval_s = 10.0;

}  // namespace

class Streamer::Run {
  public:
    Run(Driver& driver, const sessions::Trajectory& trajectory, const JogSettings* jog, RunLog& log,
        const StreamerOptions& options, const StreamerCallbacks& callbacks)
        : driver_(driver),
          trajectory_(trajectory),
          jog_(jog),
          log_(log),
          options_(options),
          callbacks_(callbacks),
          cursor_(trajectory),
          period_s_(1.0 / trajectory.rate_hz),
          pacer_(period_s_, options.time_scale, options.spin_margin),
          watchdog_(options.watchdog_bound),
          poses_(driver.mechanism()),
          speed_(options.speed_fraction),
          requested_speed_(options.speed_fraction),
          rate_(options.speed_fraction),
          ramp_(options.speed_fraction, options.speed_fraction, 0.0, 0.0) {
        progress_.plan_duration_s = trajectory.duration_s();
        progress_.speed_fraction = speed_;
    }

    void request_speed(double fraction) {
        requested_speed_.store(fraction);
        request(kSpeed);
    }

    void hold_jog(const JogMove& move) {
        std::lock_guard lock(jog_mutex_);
        held_move_ = move;
        held_until_ = Clock::now() + jog_->hold_timeout;
    }
    void release_jog() {
        std::lock_guard lock(jog_mutex_);
        held_move_.reset();
    }

    void request_program_stop() {
        stopped_by_program_.store(true);
        request(kEmergencyStop);
    }

    void request(Command command) {
        commands_.fetch_or(command);
        if (command == kEmergencyStop) {
            pacer_.interrupt();
        }
    }

    StreamProgress progress() const {
        std::lock_guard lock(progress_mutex_);
        return progress_;
    }

    StreamOutcome execute() {
        StreamOutcome outcome;
        ask_for_realtime_scheduling();
        if (!is_valid_speed_fraction(speed_)) {
            outcome.outcome = RunOutcome::kStopped;
            outcome.reason = format("the speed %g is not between %.0f %% and %.0f %% of the plan's", speed_,
                                    kMinSpeedFraction * 100.0, kMaxSpeedFraction * 100.0);
            set_state(StreamerState::kFinished, outcome.reason, false);
            outcome.progress = progress();
            return outcome;
        }
        if (jog_) {
            if (const std::optional<std::string> refused = refuse_jog_settings()) {
                outcome.outcome = RunOutcome::kStopped;
                outcome.reason = *refused;
                set_state(StreamerState::kFinished, outcome.reason, false);
                outcome.progress = progress();
                return outcome;
            }
        } else if (speed_ != 1.0) {
            event(EventKind::kSpeed, format("speed %.0f %% of the plan's from the start", speed_ * 100.0),
                  event_code::kSpeedAtStart, {{"percent", event_code::number_arg(speed_ * 100.0)}});
        }
        try {
            connect();
            loop();
        } catch (const RunEnded& ended) {
            outcome.outcome = ended.outcome;
            outcome.reason = ended.reason;
            outcome.fault = ended.fault;
        } catch (const LimitViolation& refused) {
            outcome = fault(refused.what(), fault_args(fault_cause::kLimiter));
        } catch (const DeviceError& error) {
            outcome = fault(error.what(), fault_args(fault_cause::kLink));
        } catch (const std::exception& error) {
            outcome = fault(error.what(), fault_args(fault_cause::kProgram));
        }
        run_time_s_ = host_time_s_;  // what was queued and never came due was never executed
        drain_feedback();
        if (std::optional<HaltUnconfirmed> unconfirmed = halt_unconfirmed()) {
            outcome = halt_not_confirmed(*unconfirmed, outcome);
        }
        driver_.disconnect();
        note_what_was_not_believed();
        set_state(StreamerState::kFinished, outcome.reason.empty() ? "completed" : outcome.reason, false);
        outcome.progress = progress();
        return outcome;
    }

  private:
    // ---- start -------------------------------------------------------------------------------------------
    void ask_for_realtime_scheduling() {
        if (options_.realtime_priority <= 0) {
            return;
        }
        sched_param parameters{};
        parameters.sched_priority = options_.realtime_priority;
        const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &parameters);
        note(error == 0 ? format("pacing thread: SCHED_FIFO priority %d", options_.realtime_priority)
                        : format("pacing thread: default scheduler, real-time priority not permitted (%s); "
                                 "setpoints may be late when the machine is busy",
                                 std::strerror(error)));
    }

    void connect() {
        set_state(StreamerState::kConnecting, "connecting to " + driver_.name());
        if (!jog_ && trajectory_.samples.empty()) {
            throw_setup_fault("the trajectory has no samples");
        }
        const Capabilities capabilities = driver_.connect();
        connected_once_ = true;
        const SafetyLimits& limits = driver_.limits();
        note(format("connected to %s (%s): stroke %.4f..%.4f m, speed %.4f m/s, up to %.0f Hz",
                    driver_.name().c_str(), capabilities.firmware.c_str(), limits.stroke_min_m,
                    limits.stroke_max_m, limits.max_speed_m_s, capabilities.max_rate_hz));
        const double max_rate_hz = std::min(capabilities.max_rate_hz, options_.max_rate_hz);
        if (!(trajectory_.rate_hz > 0.0) || trajectory_.rate_hz > max_rate_hz) {
            throw_setup_fault(format("the plan's rate %.0f Hz is above what the device accepts (%.0f Hz)",
                                     trajectory_.rate_hz, max_rate_hz));
        }
        set_tracking_bound(limits);
        judge_.emplace(judge_settings(capabilities, limits));
        if (capabilities.has_timed_queue() && !jog_) {
            setup_timed_queue(capabilities);
        }
        pacer_.start();
        watchdog_.arm(Clock::now());
        driver_.heartbeat();
    }

    /// The tracking bound grows with the device's speed, and the motion's windows with it (several bounds, so
    /// that a lagging leg's error stays a small part of a window).
    void set_tracking_bound(const SafetyLimits& limits) {
        tracking_bound_m_ =
            std::max(options_.tracking_error_max_m, limits.max_speed_m_s * options_.tracking_lag_s);
        MotionFollowingSettings following;
        following.window_excursion_m = kWindowTrackingBounds * tracking_bound_m_;
        following_ = MotionFollowing(following);
        if (tracking_bound_m_ > options_.tracking_error_max_m) {
            note(format("tracking bound %.1f mm: the device's top speed %.3f m/s for %.0f ms of lag",
                        tracking_bound_m_ * 1e3, limits.max_speed_m_s, options_.tracking_lag_s * 1e3));
        }
        std::lock_guard lock(progress_mutex_);
        progress_.tracking_bound_m = tracking_bound_m_;
    }

    /// The device's lengths are believed within either stroke, the device's or the profile's, widened by the
    /// tracking bound; its clock may run ahead of the host's by the watchdog bound and two periods.
    FeedbackJudgeSettings judge_settings(const Capabilities& capabilities, const SafetyLimits& limits) const {
        FeedbackJudgeSettings settings;
        settings.stroke_min_m = std::min(capabilities.stroke_min_m, limits.stroke_min_m);
        settings.stroke_max_m = std::max(capabilities.stroke_max_m, limits.stroke_max_m);
        settings.length_margin_m = tracking_bound_m_;
        settings.time_scale = options_.time_scale;
        settings.clock_slack_s =
            std::chrono::duration<double>(options_.watchdog_bound).count() * options_.time_scale +
            2.0 * period_s_;
        return settings;
    }

    // ---- protocol version 2: the timed queue -------------------------------------------------------------
    /// An event or a state change computed for a run time still ahead.
    struct Deferred {
        double t_s;
        std::optional<sessions::RunEvent> event;
        std::optional<StreamerState> state;
        std::string why;
    };
    /// How the run ends once the device has executed its last queued setpoint.
    struct Final {
        RunOutcome outcome;
        std::string reason;
        EventKind kind;
        std::string message;
        std::string_view code;
        double run_s;
        /// The last setpoint's device time and lengths: the answer that ends the motion must be at them.
        double device_s = 0.0;
        kinematics::LegLengths lengths_m = kinematics::LegLengths::Zero();
    };
    /// The end of the motion, with the last setpoint queued (schedule_.back()).
    Final final_after_last_setpoint(RunOutcome outcome, std::string reason, EventKind kind,
                                    std::string message, std::string_view code) const {
        return Final{outcome,
                     std::move(reason),
                     kind,
                     std::move(message),
                     code,
                     run_time_s_,
                     schedule_.back().device_s,
                     schedule_.back().logged.commanded.lengths_m};
    }
    /// What a tick's computation of the next setpoint changes, so that a cut can go back to it.
    struct Playhead {
        StreamerState state;
        double plan_time_s;
        double rate;
        RateRamp ramp;
        bool plan_finished;
        std::optional<Glide> glide;
        double glide_started_s;
        sessions::TrajectorySample last_commanded;
        std::int64_t next_sample_sequence;
        std::optional<Final> final_state;
    };
    /// One setpoint in the host's mirror of the device's queue.
    struct Scheduled {
        double run_s;
        double device_s;
        sessions::LoggedSample logged;
        double plan_time_s;
        std::optional<Playhead> before;  // the state that computed it
    };

    void setup_timed_queue(const Capabilities& capabilities) {
        if (!(options_.queue_lead_s > 0.0) || !std::isfinite(options_.queue_lead_s)) {
            throw_setup_fault(
                format("the queue lead %g s is not a positive number of seconds", options_.queue_lead_s));
        }
        // One entry is being executed, one more may be due early, and the host counts what is ahead by its
        // estimate of the device's clock, which the schedule may be off by its dead band either way.
        const double queue_holds_s =
            static_cast<double>(capabilities.queue_depth - 2) * period_s_ - 2.0 * kMaxOffsetDeadband_s;
        lead_s_ = std::min(options_.queue_lead_s, queue_holds_s);
        lead_ticks_ = static_cast<std::int64_t>(std::floor(lead_s_ / period_s_ + 1e-9));
        lead_s_ = static_cast<double>(lead_ticks_) * period_s_;
        if (lead_s_ < period_s_) {
            throw_setup_fault(
                format("the device's queue holds %lld setpoints: too few to queue even one period "
                       "(%.1f ms) ahead",
                       static_cast<long long>(capabilities.queue_depth), period_s_ * 1e3));
        }
        timed_ = true;
        QueueLimits limits;
        limits.max_ahead_s = lead_s_ + 2.0 * period_s_ + kLeadSlack_s;
        limits.max_gap_s = 1.5 * period_s_;
        limits.depth = static_cast<std::size_t>(capabilities.queue_depth);
        driver_.set_queue_limits(limits);
        note(
            format("protocol version %d: setpoints queued %.0f ms ahead on the device's clock (its queue "
                   "holds %lld, interpolated at %.0f Hz)%s",
                   capabilities.protocol_version, lead_s_ * 1e3,
                   static_cast<long long>(capabilities.queue_depth), capabilities.control_rate_hz,
                   lead_s_ < options_.queue_lead_s
                       ? format("; the lead asked for, %.0f ms, is more than the queue holds",
                                options_.queue_lead_s * 1e3)
                             .c_str()
                       : ""));
    }

    /// The states in which the platform follows setpoints the streamer sends (and, with a version 2 device,
    /// queues).
    bool follows_setpoints() const {
        switch (state_) {
            case StreamerState::kLeadIn:
            case StreamerState::kPlaying:
            case StreamerState::kPausing:
            case StreamerState::kPaused:
            case StreamerState::kResuming:
            case StreamerState::kStopping:
                return true;
            default:
                return false;
        }
    }

    double host_seconds(Clock::time_point instant) const {
        return std::chrono::duration<double>(instant - pacer_.deadline_of(0)).count() * options_.time_scale;
    }
    double device_now_s() const { return clock_.device_at(host_seconds(Clock::now())); }
    /// Run times are whole ticks, so that comparing them is exact.
    double playhead_s() const { return static_cast<double>(playhead_tick_) * period_s_; }

    double offset_deadband_s() const {
        return std::clamp(2.0 * clock_.uncertainty_s(), kOffsetDeadband_s, kMaxOffsetDeadband_s);
    }

    /// The device time run time run_s is executed at: the estimate's offset, slewed smoothly.
    double device_time_of(double run_s) {
        const double target_s = clock_.offset_s(run_s);
        if (!schedule_offset_s_) {
            schedule_offset_s_ = target_s;
        } else {
            // Within the estimate's own uncertainty it cannot tell better: the schedule keeps its offset,
            // and the motion its timing. Beyond, it follows (a drifting clock), smoothly.
            const double deadband_s = offset_deadband_s();
            const double error_s = target_s - *schedule_offset_s_;
            if (std::abs(error_s) > deadband_s) {
                const double slew_s = (kMaxOffsetSlew + std::abs(clock_.drift_ppm()) * 1e-6) * period_s_;
                *schedule_offset_s_ +=
                    std::clamp(error_s - std::copysign(deadband_s, error_s), -slew_s, slew_s);
            }
        }
        return run_s + *schedule_offset_s_;
    }

    Playhead snapshot() const {
        return {
            state_,          plan_time_s_,          rate_, ramp_, plan_finished_, glide_, glide_started_s_,
            last_commanded_, next_sample_sequence_, final_};
    }
    void restore(const Playhead& playhead) {
        plan_time_s_ = playhead.plan_time_s;
        rate_ = playhead.rate;
        ramp_ = playhead.ramp;
        plan_finished_ = playhead.plan_finished;
        glide_ = playhead.glide;
        glide_started_s_ = playhead.glide_started_s;
        last_commanded_ = playhead.last_commanded;
        next_sample_sequence_ = playhead.next_sample_sequence;
        final_ = playhead.final_state;
        final_settled_ = false;
        state_ = playhead.state;
        std::lock_guard lock(progress_mutex_);
        progress_.state = state_;
    }

    /// One host tick with a version 2 device: log what has come due, apply commands on the queued future,
    /// queue up to the lead, and end the run once its last setpoint has been executed.
    void play_timed() {
        const double host_s = host_time_s_;
        log_due(host_s);
        if (!final_ && !schedule_.empty() && schedule_.back().run_s < host_s) {
            throw_fault(
                format("the host fell %.0f ms behind its queue (the lead is %.0f ms): the device's queue "
                       "ran dry and it decelerates to a hold",
                       (host_s - schedule_.back().run_s) * 1e3, lead_s_ * 1e3),
                fault_args(fault_cause::kQueueRanDry));
        }
        if (commands_.load() & (kPause | kResume | kStop | kSpeed)) {
            // From the time it is now, which may be well after the tick's deadline when reading took long.
            const double now_s = std::max(host_s, host_seconds(Clock::now()));
            // Beyond what the device may already have reached: the schedule may be off the estimate by the
            // deadband, and the estimate off the device by its uncertainty.
            cut_after(now_s + 2.0 * period_s_ + kCutMargin_s + offset_deadband_s() +
                      2.0 * clock_.uncertainty_s());
            run_time_s_ = playhead_s();
            apply_commands();
        }
        bool sent = false;
        while (!final_ && follows_setpoints() && playhead_tick_ <= host_tick_ + lead_ticks_) {
            run_time_s_ = playhead_s();
            Playhead before = snapshot();
            const std::size_t scheduled = schedule_.size();
            step();
            if (schedule_.size() > scheduled) {
                schedule_.back().before = std::move(before);
                sent = true;
            }
            ++playhead_tick_;
        }
        run_time_s_ = host_s;
        if (final_ && host_s >= final_->run_s && !driver_.setpoint_unanswered()) {
            if (final_settled_) {
                log_due(host_s);
                if (final_->outcome == RunOutcome::kCompleted) {
                    require_motion_followed();
                }
                event(final_->kind, final_->message, final_->code);
                throw RunEnded{final_->outcome, final_->reason};
            }
            require_settled_in_time(host_s);
        }
        if (!sent) {
            driver_.heartbeat();  // nothing to queue: the device still hears from the host every tick
        }
    }

    /// The device must say it holds at the last setpoint within the watchdog bound of its time.
    void require_settled_in_time(double host_s) {
        const double waited_s = host_s - final_->run_s;
        const double bound_s = std::chrono::duration<double>(watchdog_.bound()).count() * options_.time_scale;
        if (waited_s <= bound_s) {
            return;
        }
        const double waited_ms = waited_s / options_.time_scale * 1e3;
        throw_fault(
            format("the device did not report holding at the motion's last setpoint %.0f ms after it "
                   "was due (the bound is %.0f ms)%s",
                   waited_ms, milliseconds(watchdog_.bound()),
                   last_feedback_ ? (": it says it is " + state_name(last_feedback_->state)).c_str() : ""),
            fault_args(fault_cause::kNotSettled,
                       {{"waited_ms", event_code::number_arg(waited_ms)},
                        {"bound_ms", event_code::number_arg(milliseconds(watchdog_.bound()))}}));
    }

    /// Discards what is queued beyond run time cut_s, on the device and here, and goes back to the state
    /// that computed the first setpoint discarded.
    void cut_after(double cut_s) {
        std::size_t keep = schedule_.size();
        while (keep > logged_ && schedule_[keep - 1].run_s > cut_s) {
            --keep;
        }
        if (keep == schedule_.size()) {
            return;
        }
        const Scheduled& first_dropped = schedule_[keep];
        std::erase_if(deferred_,
                      [&](const Deferred& deferred) { return deferred.t_s >= first_dropped.run_s; });
        playhead_tick_ = std::llround(first_dropped.run_s / period_s_);
        restore(*first_dropped.before);
        driver_.cut_queue(keep > 0 ? schedule_[keep - 1].device_s : first_dropped.device_s - 0.5 * period_s_);
        schedule_.erase(schedule_.begin() + static_cast<std::ptrdiff_t>(keep), schedule_.end());
    }

    /// Queues one setpoint for run time run_time_s_ on the device's clock; logged when its time comes.
    void queue_setpoint(const sessions::TrajectorySample& sample, sessions::LoggedSample logged) {
        const double device_s = device_time_of(run_time_s_);
        driver_.send_timed_setpoint(device_s, sample.lengths_m, sending_last_, device_now_s(),
                                    logged.sequence);
        sending_last_ = false;
        ++next_sample_sequence_;
        last_commanded_ = sample;
        logged.commanded = sample;
        logged.commanded.t_s = run_time_s_;
        schedule_.push_back(Scheduled{run_time_s_, device_s, std::move(logged), plan_time_s_, std::nullopt});
    }

    /// Pushes to the log every queued setpoint whose time has come.
    void log_due(double host_s) {
        while (logged_ < schedule_.size() && schedule_[logged_].run_s <= host_s) {
            const Scheduled& due = schedule_[logged_++];
            log_.push(due.logged);
            std::lock_guard lock(progress_mutex_);
            ++progress_.setpoints_sent;
            progress_.commanded = due.logged.commanded;
            progress_.plan_time_s = due.plan_time_s;
            progress_.exercise_index = due.logged.commanded.exercise_index;
            progress_.repetition = due.logged.commanded.repetition;
        }
        publish_due(host_s);
        while (logged_ > 1 && schedule_.front().run_s < host_s - kScheduleHistory_s) {
            schedule_.pop_front();
            --logged_;
        }
        if (clock_.ready() && host_s >= next_clock_note_s_) {
            next_clock_note_s_ = host_s + kClockNoteInterval_s;
            note_clock();
        }
    }

    void note_clock() {
        note(format("device clock: offset %+.6f s, drift %+.1f ppm, uncertainty %.3f ms (from %zu answers)",
                    clock_.offset_s(host_time_s_), clock_.drift_ppm(), clock_.uncertainty_s() * 1e3,
                    clock_.answers()));
    }

    /// The logged sample the device was executing when the frame an answer answers reached it: the last
    /// one logged before the frame left (the device answers on arrival).
    std::optional<std::int64_t> executing_when_sent(Clock::time_point sent_at) const {
        const double sent_s = host_seconds(sent_at) + 1e-9;
        std::optional<std::int64_t> sequence;
        for (std::size_t i = 0; i < logged_ && schedule_[i].run_s <= sent_s; ++i) {
            sequence = schedule_[i].logged.sequence;
        }
        return sequence;
    }

    /// Where the queue had the legs at device time device_s: the device's own interpolation.
    kinematics::LegLengths queued_lengths_at(double device_s) const {
        const auto after = std::find_if(schedule_.begin(), schedule_.end(),
                                        [&](const Scheduled& entry) { return entry.device_s > device_s; });
        if (after == schedule_.begin()) {
            return schedule_.front().logged.commanded.lengths_m;
        }
        if (after == schedule_.end()) {
            return schedule_.back().logged.commanded.lengths_m;
        }
        const Scheduled& before = *(after - 1);
        const double fraction = (device_s - before.device_s) / (after->device_s - before.device_s);
        return before.logged.commanded.lengths_m +
               fraction * (after->logged.commanded.lengths_m - before.logged.commanded.lengths_m);
    }

    // ---- the loop ----------------------------------------------------------------------------------------
    void loop() {
        while (true) {
            const Pacer::Tick tick = pacer_.wait_next();
            if (commands_.load() & kEmergencyStop) {
                emergency_stop();
            }
            if (tick.interrupted) {
                continue;
            }
            run_time_s_ = static_cast<double>(tick.index) * period_s_;
            host_time_s_ = run_time_s_;
            host_tick_ = tick.index;
            note_pacing(tick);
            // Woken this late, the answers waited for us, not we for them: do not hold that against the
            // device.
            judge_lateness_ = tick.lateness < watchdog_.bound() / 2;
            take_feedback(tick.woke);
            if (const std::optional<std::string> error = log_.error(); error && !log_failure_noted_) {
                log_failure_noted_ = true;
                stop_reason_ = "the run log cannot be written (" + *error + ")";
                stop_code_ = event_code::kStoppedLogFailure;
                stop_args_ = {{"error", *error}};
                commands_.fetch_or(kStop);
            }
            if (timed_ && follows_setpoints()) {
                play_timed();
            } else {
                apply_commands();
                step();
            }
            publish_progress(tick.woke);
        }
    }

    void note_pacing(const Pacer::Tick& tick) {
        const double lateness_ms = milliseconds(tick.lateness);
        std::lock_guard lock(progress_mutex_);
        progress_.run_time_s = run_time_s_;
        progress_.ticks_skipped += tick.skipped;
        progress_.max_lateness_ms = std::max(progress_.max_lateness_ms, lateness_ms);
    }

    // ---- feedback ----------------------------------------------------------------------------------------
    void take_feedback(Clock::time_point now) {
        const FeedbackBatch batch = driver_.poll_feedback();
        count(batch);
        corrupted_lines_.add(static_cast<std::int64_t>(batch.feedback.size()) + batch.stale,
                             batch.corrupted_lines);
        if (corrupted_lines_.too_many()) {
            throw_fault(
                format("the link corrupted %zu of the last %zu lines from the device (more than %zu): "
                       "it cannot be trusted",
                       corrupted_lines_.corrupted(), corrupted_lines_.lines(), CorruptedLines::kMaxCorrupted),
                fault_args(fault_cause::kLink));
        }
        for (const Feedback& feedback : batch.feedback) {
            take_answer(feedback, now);
        }
        if (batch.stale_alarm) {
            if (const std::optional<std::string> reported = judge_->stale(*batch.stale_alarm)) {
                throw_fault(*reported, judged_cause(*batch.stale_alarm));
            }
        }
        for (const std::string& warning : batch.warnings) {
            warn(warning);
        }
        if (batch.failure) {
            throw_fault(*batch.failure, fault_args(fault_cause::kLink));
        }
        check_for_answers_overdue(now);
    }

    void count(const FeedbackBatch& batch) {
        stale_since_answer_ += batch.stale;
        std::lock_guard lock(progress_mutex_);
        progress_.stale_answers += batch.stale;
        progress_.corrupted_lines += batch.corrupted_lines;
        progress_.excess_lines += batch.excess_lines;
        progress_.excused_answers += batch.excused;
    }

    /// Feedback that answers a frame the host sent and had not had answered: the only kind that counts.
    void take_answer(const Feedback& feedback, Clock::time_point now) {
        watchdog_.feed(now);
        stale_since_answer_ = 0;
        {
            std::lock_guard lock(progress_mutex_);
            ++progress_.feedback_received;
            progress_.measured_m = feedback.measured_m;
        }
        last_feedback_ = feedback;
        const bool answers_setpoint = is_setpoint(feedback.answered.kind) && feedback.answered.reference >= 0;
        if (answers_setpoint || (timed_ && !schedule_.empty())) {
            log_answer(feedback);  // with a queue, every answer measures the sample being executed
        }
        if (const std::optional<std::string> refused = judge_->answer(feedback, now)) {
            throw_fault(*refused, judged_cause(feedback));
        }
        if (timed_) {
            clock_.add(host_seconds(feedback.answered.sent_at), host_seconds(now), feedback.device_time_s);
            check_clock_rate();
        }
        if (answers_setpoint) {
            check_answer(feedback, now);
        } else if (timed_ && !schedule_.empty()) {
            // A heartbeat's or a cut's answer while anything is queued or held measures the legs too.
            check_tracking(feedback, queued_lengths_at(feedback.device_time_s), "where its queue had it");
        } else if (!timed_ && next_sample_sequence_ > 0 && follows_setpoints()) {
            check_tracking(feedback, last_commanded_.lengths_m, "where its last setpoint held it");
        }
        if (timed_) {
            note_settled_at_final(feedback);
        }
    }

    void check_clock_rate() {
        if (clock_.span_s() >= kClockRateJudgedAfter_s && std::abs(clock_.drift_ppm()) > kMaxClockDrift_ppm) {
            throw_fault(
                format("the device's clock runs %+.0f ppm from the host's (the bound is %.0f ppm): no "
                       "crystal is that far off, and the motion's timing cannot be trusted to it",
                       clock_.drift_ppm(), kMaxClockDrift_ppm),
                fault_args(fault_cause::kDeviceAnswer));
        }
    }

    /// Protocol version 2: the motion's end is believed only from an answer stamped at or after the last
    /// setpoint's device time, holding (ready) where that setpoint put the legs.
    void note_settled_at_final(const Feedback& feedback) {
        if (!final_ || final_settled_ || feedback.device_time_s < final_->device_s ||
            feedback.state != DeviceState::kReady) {
            return;
        }
        check_tracking(feedback, final_->lengths_m, "the motion's last setpoint");
        final_settled_ = true;
    }

    void check_answer(const Feedback& feedback, Clock::time_point now) {
        const SentFrame& answered = feedback.answered;
        const auto delay = now - answered.sent_at;
        if (judge_lateness_ && delay > watchdog_.bound()) {
            throw_fault(
                format("late feedback: the answer to setpoint %lld came after %.0f ms (the bound is %.0f ms)",
                       static_cast<long long>(answered.reference), milliseconds(delay),
                       milliseconds(watchdog_.bound())),
                fault_args(fault_cause::kNoAnswer,
                           {{"waited_ms", event_code::number_arg(milliseconds(delay))},
                            {"bound_ms", event_code::number_arg(milliseconds(watchdog_.bound()))}}));
        }
        // A timed setpoint is for later: the legs are measured against where the queue had them when the
        // device stamped its answer.
        const bool timed = answered.kind == FrameKind::kTimedSetpoint && !schedule_.empty();
        check_tracking(feedback, timed ? queued_lengths_at(feedback.device_time_s) : answered.lengths_m,
                       timed ? "where its queue had it" : "its setpoint");
    }

    /// The legs measured against where they were commanded to be: each within the tracking bound, and the
    /// motion followed (MotionFollowing), so that a motion smaller than the bound is judged too.
    void check_tracking(const Feedback& feedback, const kinematics::LegLengths& expected_m,
                        const char* expected_what) {
        const kinematics::LegLengths error_m = (feedback.measured_m - expected_m).cwiseAbs();
        int leg = 0;
        if (error_m.maxCoeff(&leg) > tracking_bound_m_) {
            throw_fault(format("leg %d measured %.6f m, %.6f m from %s %.6f m (the bound is %.6f m): "
                               "a stalled actuator or a drifting sensor",
                               leg + 1, feedback.measured_m[leg], error_m[leg], expected_what,
                               expected_m[leg], tracking_bound_m_),
                        fault_args(fault_cause::kNotFollowing,
                                   {{"actuator", std::to_string(leg + 1)},
                                    {"error_mm", event_code::number_arg(error_m[leg] * 1e3)},
                                    {"bound_mm", event_code::number_arg(tracking_bound_m_ * 1e3)}}));
        }
        if (const std::optional<MotionNotFollowed> missed =
                following_.add(host_time_s_, expected_m, feedback.measured_m)) {
            throw_not_followed(*missed);
        }
    }

    [[noreturn]] void throw_not_followed(const MotionNotFollowed& missed) {
        throw_fault(
            format("leg %d made %.0f %% of the %.3f mm it was commanded to move: the platform did "
                   "not follow the motion (a stalled actuator, an unpowered drive, or a sensor that "
                   "does not see it)",
                   missed.leg + 1, missed.followed_fraction * 100.0, missed.commanded_excursion_m * 1e3),
            fault_args(fault_cause::kMotionNotFollowed,
                       {{"actuator", std::to_string(missed.leg + 1)},
                        {"commanded_mm", event_code::number_arg(missed.commanded_excursion_m * 1e3)},
                        {"followed_percent", event_code::number_arg(missed.followed_fraction * 100.0)}}));
    }

    /// A run completes only if the motion not yet judged was followed too.
    void require_motion_followed() {
        if (const std::optional<MotionNotFollowed> missed = following_.judge_rest()) {
            throw_not_followed(*missed);
        }
    }

    /// The watchdog: no answer for longer than the bound, or a frame (the oldest unanswered setpoint, or
    /// any other) waiting longer than the bound for its answer, whatever else the device sent meanwhile.
    /// Never excused by a late tick: everything the device sent by now has just been read.
    void check_for_answers_overdue(Clock::time_point now) {
        if (watchdog_.expired(now)) {
            std::string reason =
                format("no feedback from the device for %.0f ms (the bound is %.0f ms)",
                       milliseconds(watchdog_.silence(now)), milliseconds(watchdog_.bound()));
            if (stale_since_answer_ > 0) {
                reason += format(
                    "; %lld stale frames came meanwhile, acknowledging frames already answered or "
                    "never pending, which answer nothing",
                    static_cast<long long>(stale_since_answer_));
            }
            throw_fault(
                reason,
                fault_args(fault_cause::kNoAnswer,
                           {{"waited_ms", event_code::number_arg(milliseconds(watchdog_.silence(now)))},
                            {"bound_ms", event_code::number_arg(milliseconds(watchdog_.bound()))}}));
        }
        const SentFrame* oldest = driver_.oldest_unanswered();
        if (oldest && now - oldest->sent_at > watchdog_.bound()) {
            throw_fault(
                format("no answer to %s for %.0f ms (the bound is %.0f ms)", describe_frame(*oldest).c_str(),
                       milliseconds(now - oldest->sent_at), milliseconds(watchdog_.bound())),
                fault_args(fault_cause::kNoAnswer,
                           {{"waited_ms", event_code::number_arg(milliseconds(now - oldest->sent_at))},
                            {"bound_ms", event_code::number_arg(milliseconds(watchdog_.bound()))}}));
        }
    }

    /// An answer to a setpoint is the measurement of the sample it answers, or with a timed queue of the
    /// sample the device was executing when it answered.
    void log_answer(const Feedback& feedback) {
        if (!timed_) {
            log_measurement(feedback.answered.reference, feedback);
        } else if (const std::optional<std::int64_t> executing =
                       executing_when_sent(feedback.answered.sent_at)) {
            log_measurement(*executing, feedback);
        }
    }

    void log_measurement(std::int64_t sample_sequence, const Feedback& feedback) {
        sessions::Measurement measurement;
        measurement.sequence = sample_sequence;
        measurement.lengths_m = feedback.measured_m;
        measurement.device =
            sessions::DeviceReport{feedback.device_time_s, state_name(feedback.state), feedback.fault_bits};
        const MeasuredPoses::Solved pose =
            poses_.solve(feedback.measured_m, "the measurement of sample " + std::to_string(sample_sequence));
        measurement.angles_rad = pose.angles_rad;
        if (pose.warning) {
            warn(*pose.warning);
        }
        {
            std::lock_guard lock(progress_mutex_);
            progress_.measured_angles_rad = measurement.angles_rad;
            progress_.unposed_measurements = poses_.unsolved();
        }
        log_.push(measurement);
    }

    /// After the end: what is already on its way back is still logged (no fault checks any more), for as
    /// long as the watchdog gives any answer. It was capped at 50 ms, which a loaded machine overran: the
    /// last setpoints of a completed run were then logged without the measurement the device did send.
    ///
    /// A halt sent (halt_device) is waited for the same way, to its own deadline: the answer to the stop
    /// frame says whether the device halted (HaltConfirmation).
    void drain_feedback() {
        if (!driver_.is_connected()) {
            return;
        }
        auto until = Clock::now() + watchdog_.bound();
        if (halt_) {
            until = std::max(until, halt_->deadline());
        }
        const auto awaited = [&] {
            return driver_.setpoint_unanswered() || (halt_ && halt_->waiting(Clock::now()));
        };
        while (awaited() && Clock::now() < until) {
            const FeedbackBatch batch = driver_.poll_feedback();
            count(batch);
            for (const Feedback& feedback : batch.feedback) {
                if (is_setpoint(feedback.answered.kind) && feedback.answered.reference >= 0) {
                    log_answer(feedback);
                }
                if (halt_) {
                    halt_->answer(feedback);
                }
            }
            if (batch.failure) {
                if (halt_) {
                    halt_->link_failed(*batch.failure);
                }
                return;
            }
            QThread::usleep(1000);
        }
    }

    /// What the device sent that answered nothing or could not be used, in one event at the end.
    void note_what_was_not_believed() {
        const StreamProgress counted = progress();
        std::string summary;
        const auto add = [&summary](std::int64_t count, const char* what) {
            if (count > 0) {
                summary += (summary.empty() ? "" : ", ") + std::to_string(count) + " " + what;
            }
        };
        add(counted.stale_answers, "stale frames (answering nothing)");
        add(counted.corrupted_lines, "corrupted lines");
        add(counted.excess_lines, "lines beyond what the host's frames explain (dropped unread)");
        add(counted.excused_answers, "answers lost to a corrupted line");
        if (!summary.empty()) {
            note("from the device: " + summary);
        }
        if (const std::optional<std::string> unposed = poses_.summary()) {
            note(*unposed);
        }
        if (warnings_ > kMaxWarningEvents) {
            note(format("%d warnings in all, the first %d of them logged one by one", warnings_,
                        kMaxWarningEvents));
        }
        if (timed_ && clock_.ready()) {
            note_clock();
        }
    }

    // ---- commands ----------------------------------------------------------------------------------------
    void apply_commands() {
        // Takes every command but the emergency stop, which stays set until the loop halts on it: one
        // pressed while this tick read the answers (after the loop last looked) was erased here before.
        const unsigned commands = commands_.fetch_and(kEmergencyStop) & ~unsigned{kEmergencyStop};
        if (jog_) {
            if ((commands & kStop) && !jog_ending_) {
                end_jog(stop_reason_);
            }
            return;  // a jog has no plan to pause or to play slower
        }
        if (commands & kSpeed) {
            change_speed(requested_speed_.load());
        }
        if (commands & kStop) {
            begin_stop(stop_reason_.empty() ? "stopped by the user" : stop_reason_);
            return;
        }
        if ((commands & kPause) &&
            (state_ == StreamerState::kPlaying || state_ == StreamerState::kResuming)) {
            ramp_ = RateRamp(rate_, 0.0, run_time_s_, options_.ramp_s * rate_);
            set_state(StreamerState::kPausing, format("pause at plan time %.2f s", plan_time_s_), true,
                      event_code::kPausedAt, plan_time_arg());
        }
        if ((commands & kResume) && (state_ == StreamerState::kPaused || state_ == StreamerState::kPausing)) {
            ramp_ = RateRamp(rate_, speed_, run_time_s_, options_.ramp_s * std::abs(speed_ - rate_));
            set_state(StreamerState::kResuming, format("resume at plan time %.2f s", plan_time_s_), true,
                      event_code::kResumedAt, plan_time_arg());
        }
    }

    /// While the plan plays (or resumes) the rate ramps to the new speed as a resume does; paused or
    /// stopping, the speed is kept for the next resume. The ramp lasts ramp_s per unit of rate changed, so
    /// the acceleration it adds is never more than a pause's.
    void change_speed(double fraction) {
        if (fraction == speed_) {
            return;
        }
        const double was = speed_;
        speed_ = fraction;
        {
            std::lock_guard lock(progress_mutex_);
            progress_.speed_fraction = speed_;
        }
        if (state_ == StreamerState::kPlaying || state_ == StreamerState::kResuming) {
            ramp_ = RateRamp(rate_, speed_, run_time_s_, options_.ramp_s * std::abs(speed_ - rate_));
        }
        sessions::EventArgs args = plan_time_arg();
        args["percent"] = event_code::number_arg(speed_ * 100.0);
        args["was_percent"] = event_code::number_arg(was * 100.0);
        event(EventKind::kSpeed,
              format("speed %.0f %% of the plan's (was %.0f %%) at plan time %.2f s", speed_ * 100.0,
                     was * 100.0, plan_time_s_),
              event_code::kSpeedChanged, std::move(args));
    }

    void begin_stop(const std::string& why) {
        switch (state_) {
            case StreamerState::kConnecting:
            case StreamerState::kHoming:
                // Nothing of the plan has moved yet; halt whatever the device is doing by itself.
                {
                    sessions::EventArgs args = stop_args_;
                    args["before_motion"] = event_code::yes_no_arg(true);
                    event(EventKind::kStop, why + " before motion started", stop_code_, std::move(args));
                }
                halt_device();
                throw RunEnded{RunOutcome::kStopped, why};
            case StreamerState::kLeadIn:
                set_state(StreamerState::kStopping, why, true, stop_code_, stop_args_);
                start_glide_to_neutral();
                return;
            case StreamerState::kPlaying:
            case StreamerState::kPausing:
            case StreamerState::kPaused:
            case StreamerState::kResuming:
                ramp_ = RateRamp(rate_, 0.0, run_time_s_, options_.ramp_s * rate_);
                set_state(StreamerState::kStopping, why, true, stop_code_, stop_args_);
                return;
            default:
                return;  // already stopping or finishing
        }
    }

    void emergency_stop() {
        halt_device();
        if (stopped_by_program_.load()) {
            const std::string why = "emergency stop by the program as it closed, not pressed by anyone";
            event(EventKind::kEmergencyStop, why, event_code::kHaltedAsTheProgramClosed);
            throw RunEnded{RunOutcome::kEmergencyStop, why};
        }
        event(EventKind::kEmergencyStop, "emergency stop by the user", event_code::kEmergencyStopByUser);
        throw RunEnded{RunOutcome::kEmergencyStop, "emergency stop by the user"};
    }

    void halt_device() {
        if (judge_) {
            judge_->host_halted();
        }
        const std::optional<std::uint32_t> stop = driver_.emergency_stop();
        if (connected_once_) {
            // Before the link ever opened nothing was commanded in this run: there is no halt to confirm.
            halt_.emplace(stop, Clock::now(), watchdog_.bound());
        }
    }

    /// Why the last halt sent was not confirmed by the device, once the drain has waited for its answer;
    /// nullopt when no halt was sent or the device confirmed it.
    std::optional<HaltUnconfirmed> halt_unconfirmed() {
        if (!halt_) {
            return std::nullopt;
        }
        if (halt_->waiting(Clock::now())) {
            halt_->link_failed("the device is not connected");  // the drain could not wait for it
        }
        return halt_->unconfirmed(Clock::now());
    }

    /// A halt the device did not confirm is a fault of its own, and the most urgent: the platform may still
    /// move. It replaces the outcome the halt was made for (an emergency stop, a fault, a stop before
    /// motion), whose own event stays in the log; the reason keeps that outcome's reason.
    StreamOutcome halt_not_confirmed(const HaltUnconfirmed& unconfirmed, const StreamOutcome& halted_for) {
        std::string why = describe(unconfirmed);
        if (!halted_for.reason.empty()) {
            why += "; the halt was for: " + halted_for.reason;
        }
        sessions::EventArgs cause =
            fault_args(fault_cause::kHaltUnconfirmed,
                       {{"why", halt_unconfirmed_why_name(unconfirmed.why)},
                        {"waited_ms", event_code::number_arg(unconfirmed.waited_ms)},
                        {"bound_ms", event_code::number_arg(unconfirmed.bound_ms)},
                        {"halted_for", std::string(sessions::outcome_name(halted_for.outcome))}});
        if (unconfirmed.state) {
            cause["state"] = state_name(*unconfirmed.state);
        }
        if (const auto first = halted_for.fault.find("cause"); first != halted_for.fault.end()) {
            cause["halted_for_cause"] = first->second;
        }
        cause["reason"] = why;
        event(EventKind::kFault, why, event_code::kDeviceFault, cause);
        return {RunOutcome::kDeviceFault, why, {}, cause};
    }

    // ---- one tick ----------------------------------------------------------------------------------------
    void step() {
        switch (state_) {
            case StreamerState::kConnecting:
                return step_connecting();
            case StreamerState::kHoming:
                return step_homing();
            case StreamerState::kLeadIn:
                return step_glide(StreamerState::kLeadIn);
            case StreamerState::kPlaying:
            case StreamerState::kPausing:
            case StreamerState::kPaused:
            case StreamerState::kResuming:
                return step_playing();
            case StreamerState::kStopping:
                return glide_ ? step_glide(StreamerState::kStopping) : step_playing();
            case StreamerState::kJogging:
                return step_jogging();
            default:
                return;
        }
    }

    void step_connecting() {
        if (!last_feedback_) {
            driver_.heartbeat();
            return;
        }
        // From here on latched faults are this run's: the answers to every later frame must have none.
        // Before the reset is answered they are the old run's, and the reset clears them.
        if (jog_ && prepare_jog()) {
            return;
        }
        judge_->judge_faults_after(*driver_.last_sequence_sent());
        if (is_halted(last_feedback_->state) || last_feedback_->fault_bits != 0) {
            note("the device reported " + state_name(last_feedback_->state) +
                 " (faults: " + describe_fault_bits(last_feedback_->fault_bits) +
                 ") when connected; cleared for this new run");
            judge_->judge_faults_after(driver_.reset_faults());
        } else if (last_feedback_->state == DeviceState::kReady && !options_.home_even_when_ready) {
            note("the device is already homed (ready, no fault): no new homing move");
            begin_lead_in();
            return;
        }
        home_sequence_ = driver_.home();
        homing_started_s_ = run_time_s_;
        set_state(StreamerState::kHoming, "homing");
    }

    void step_homing() {
        const bool homed = last_feedback_ &&
                           sequence_after(last_feedback_->answered.sequence, home_sequence_) &&
                           last_feedback_->state == DeviceState::kReady;
        if (!homed) {
            if (run_time_s_ - homing_started_s_ > options_.homing_timeout_s) {
                throw_fault(format("homing did not finish within %.0f s", options_.homing_timeout_s),
                            fault_args(fault_cause::kHomingTimeout,
                                       {{"timeout_s", event_code::number_arg(options_.homing_timeout_s)}}));
            }
            driver_.heartbeat();
            return;
        }
        note(format("homed: legs at %.6f, %.6f, %.6f m", last_feedback_->measured_m[0],
                    last_feedback_->measured_m[1], last_feedback_->measured_m[2]));
        if (jog_) {
            begin_jog();
            return;
        }
        begin_lead_in();
    }

    /// From wherever the homed platform stands to the plan's first pose.
    void begin_lead_in() {
        const kinematics::ForwardKinematicsResult pose =
            kinematics::forward_kinematics(driver_.mechanism(), last_feedback_->measured_m);
        if (!pose.converged) {
            throw_fault("cannot tell the platform's pose from its measured lengths before the lead-in (" +
                            pose.failure + ")",
                        fault_args(fault_cause::kPoseUnknown));
        }
        poses_.start_from(pose.angles_rad);
        if (timed_) {
            if (!clock_.ready()) {
                throw_fault("no answer from the device has told its clock yet: nothing can be queued",
                            fault_args(fault_cause::kClockUnknown));
            }
            // The motion starts a lead from now; the ticks until then fill the queue.
            playhead_tick_ = host_tick_ + lead_ticks_;
            run_time_s_ = playhead_s();
            note_clock();
        }
        start_glide(pose.angles_rad, trajectory_.samples.front().angles_rad);
        set_state(StreamerState::kLeadIn,
                  format("lead-in to the plan's first pose (%.2f s)", glide_->duration_s()));
        if (timed_) {
            run_time_s_ = host_time_s_;
            driver_.heartbeat();  // every tick sends a frame: the queue begins filling with the next one
            return;
        }
        step_glide(StreamerState::kLeadIn);
    }

    void start_glide(const kinematics::Angles& from_rad, const kinematics::Angles& to_rad) {
        glide_.emplace(driver_.mechanism(), from_rad, to_rad, options_.glide_angular_speed_deg_s,
                       driver_.limits().max_speed_m_s * options_.glide_speed_fraction);
        glide_started_s_ = run_time_s_;
    }

    void start_glide_to_neutral() { start_glide(last_commanded_.angles_rad, kinematics::Angles::Zero()); }

    void step_glide(StreamerState phase) {
        const double elapsed_s = run_time_s_ - glide_started_s_;
        sessions::TrajectorySample sample = glide_->at(elapsed_s);
        sample.exercise_index = phase == StreamerState::kLeadIn ? 0 : last_commanded_.exercise_index;
        const bool ends = elapsed_s >= glide_->duration_s();
        sending_last_ = ends && phase == StreamerState::kStopping;
        send(sample);
        if (!ends) {
            return;
        }
        glide_.reset();
        if (phase == StreamerState::kLeadIn) {
            // The glide ends at rest; the plan starts at the speed set, as it would from a hold.
            rate_ = speed_;
            ramp_ = RateRamp(speed_, speed_, run_time_s_, 0.0);
            set_state(StreamerState::kPlaying, "playing the plan");
            return;
        }
        if (timed_) {
            final_ = final_after_last_setpoint(RunOutcome::kStopped,
                                               stop_reason_.empty() ? "stopped by the user" : stop_reason_,
                                               EventKind::kStop, "at neutral", event_code::kStoppedAtNeutral);
            return;
        }
        event(EventKind::kStop, "at neutral", event_code::kStoppedAtNeutral);
        throw RunEnded{RunOutcome::kStopped, stop_reason_.empty() ? "stopped by the user" : stop_reason_};
    }

    void step_playing() {
        rate_ = ramp_.at(run_time_s_);
        if (plan_finished_) {
            if (!driver_.setpoint_unanswered()) {
                require_motion_followed();
                event(EventKind::kNote, "completed", event_code::kCompleted);
                throw RunEnded{RunOutcome::kCompleted, {}};
            }
            // The device holds the last pose; its answers are due within the watchdog bound, or the run
            // faults (check_for_answers_overdue): this wait is bounded whatever the device does.
            driver_.heartbeat();
            return;
        }
        sessions::TrajectorySample sample = cursor_.at(plan_time_s_);
        sample.angular_velocity_rad_s *= rate_;
        sample.leg_speeds_m_s *= rate_;
        const bool ends = plan_time_s_ >= cursor_.duration_s() && state_ == StreamerState::kPlaying;
        sending_last_ = ends;
        send(sample);
        plan_finished_ = ends;
        if (timed_ && ends) {
            final_ = final_after_last_setpoint(RunOutcome::kCompleted, {}, EventKind::kNote, "completed",
                                               event_code::kCompleted);
        }
        plan_time_s_ = std::min(plan_time_s_ + rate_ * period_s_, cursor_.duration_s());
        if (state_ != StreamerState::kPlaying && ramp_.done(run_time_s_)) {
            finish_ramp();
        }
    }

    void finish_ramp() {
        switch (state_) {
            case StreamerState::kPausing:
                set_state(StreamerState::kPaused, format("holding at plan time %.2f s", plan_time_s_));
                return;
            case StreamerState::kResuming:
                set_state(StreamerState::kPlaying, "playing the plan");
                return;
            case StreamerState::kStopping:
                start_glide_to_neutral();
                note(format("held at plan time %.2f s; gliding to neutral (%.2f s)", plan_time_s_,
                            glide_->duration_s()));
                return;
            default:
                return;
        }
    }

    void send(sessions::TrajectorySample sample) {
        sessions::LoggedSample logged;
        logged.sequence = next_sample_sequence_;
        if (timed_) {
            queue_setpoint(sample, std::move(logged));
            return;
        }
        driver_.send_setpoint(run_time_s_, sample.lengths_m, logged.sequence);
        ++next_sample_sequence_;
        last_commanded_ = sample;
        logged.commanded = sample;
        logged.commanded.t_s = run_time_s_;
        log_.push(logged);
        std::lock_guard lock(progress_mutex_);
        ++progress_.setpoints_sent;
        progress_.commanded = sample;
        progress_.plan_time_s = plan_time_s_;
        progress_.exercise_index = sample.exercise_index;
        progress_.repetition = sample.repetition;
    }

    // ---- jogging ------------------------------------------------------------------------------------------
    std::optional<std::string> refuse_jog_settings() const {
        const auto bad = [](double value, double most) {
            return !std::isfinite(value) || value <= 0.0 || value > most;
        };
        if (bad(jog_->angular_speed_deg_s, kMaxJogAngularSpeed_deg_s)) {
            return format("the jog speed %g deg/s is not above 0 and at most %g deg/s",
                          jog_->angular_speed_deg_s, kMaxJogAngularSpeed_deg_s);
        }
        if (bad(jog_->leg_speed_m_s, kMaxJogLegSpeed_m_s)) {
            return format("the actuator jog speed %g m/s is not above 0 and at most %g m/s",
                          jog_->leg_speed_m_s, kMaxJogLegSpeed_m_s);
        }
        if (jog_->hold_timeout <= std::chrono::milliseconds::zero()) {
            return std::string("the jog's hold timeout is not above 0 ms");
        }
        return std::nullopt;
    }

    /// Connecting for a jog, with the device's first report: jog from where the platform stands when the
    /// device is ready, or emergency-stopped with no fault and able to hold in place; home first only when
    /// the settings allow it. Returns true when it took the tick (false: reset and home as for a plan).
    bool prepare_jog() {
        const Feedback& report = *last_feedback_;
        if (hold_sequence_) {
            const bool held = sequence_after(report.answered.sequence, *hold_sequence_) &&
                              report.state == DeviceState::kReady;
            if (held) {
                begin_jog();
            } else {
                driver_.heartbeat();  // the answer is due within the watchdog bound, or the jog faults
            }
            return true;
        }
        judge_->judge_faults_after(*driver_.last_sequence_sent());
        if (report.state == DeviceState::kReady && report.fault_bits == 0) {
            begin_jog();
            return true;
        }
        const bool releasable = report.state == DeviceState::kEmergencyStopped && report.fault_bits == 0 &&
                                driver_.capabilities().can_hold_in_place();
        if (releasable) {
            hold_sequence_ = driver_.hold_in_place();
            note("the device was emergency-stopped with no fault: told to hold where the legs are");
            return true;
        }
        if (jog_->home_when_needed) {
            return false;
        }
        throw RunEnded{RunOutcome::kStopped, why_jog_needs_homing(report)};
    }

    std::string why_jog_needs_homing(const Feedback& report) const {
        std::string state = state_name(report.state);
        if (report.fault_bits != 0) {
            state += " with faults " + describe_fault_bits(report.fault_bits);
        }
        const std::string why =
            report.state == DeviceState::kEmergencyStopped && report.fault_bits == 0
                ? format("it speaks protocol version %d, which cannot release an emergency stop in place",
                         driver_.capabilities().protocol_version)
                : "it is not homed and holding";
        return "the device reported " + state + " and " + why +
               ": it needs a reset and a homing move before it can jog (take the foot off the platform "
               "first)";
    }

    /// From where the legs are measured: the first setpoint holds there.
    void begin_jog() {
        const kinematics::ForwardKinematicsResult pose =
            kinematics::forward_kinematics(driver_.mechanism(), last_feedback_->measured_m);
        if (!pose.converged) {
            throw_fault("cannot tell the platform's pose from its measured lengths before jogging (" +
                            pose.failure + ")",
                        fault_args(fault_cause::kPoseUnknown));
        }
        poses_.start_from(pose.angles_rad);
        jog_sample_ = sessions::TrajectorySample{};
        jog_sample_.angles_rad = pose.angles_rad;
        jog_sample_.lengths_m = last_feedback_->measured_m;
        set_state(StreamerState::kJogging, "jogging from " + describe_angles(pose.angles_rad));
        send(jog_sample_);
    }

    void step_jogging() {
        if (jog_ending_) {
            step_jog_ending();
            return;
        }
        const std::optional<JogMove> move = held_move();
        sessions::TrajectorySample sample = jog_sample_;
        sample.angular_velocity_rad_s.setZero();
        sample.leg_speeds_m_s.setZero();
        if (move) {
            if (std::optional<sessions::TrajectorySample> next = jog_step(*move)) {
                sample = *next;
            }
        }
        jog_sample_ = sample;
        send(sample);
    }

    /// The control held now; one not said again within hold_timeout is let go (and said so).
    std::optional<JogMove> held_move() {
        std::optional<JogMove> move;
        bool expired = false;
        {
            std::lock_guard lock(jog_mutex_);
            if (held_move_ && Clock::now() > held_until_) {
                held_move_.reset();
                expired = true;
            }
            move = held_move_;
        }
        if (move != moving_) {
            if (moving_) {
                note("jog " + describe_jog_move(*moving_) + " ended at " +
                     describe_angles(jog_sample_.angles_rad) +
                     (expired ? format(": the control was not held again within %lld ms",
                                       static_cast<long long>(jog_->hold_timeout.count()))
                              : std::string()));
            }
            if (move) {
                note("jog " + describe_jog_move(*move) + " from " + describe_angles(jog_sample_.angles_rad));
            }
            moving_ = move;
            held_because_.reset();
            std::lock_guard lock(progress_mutex_);
            progress_.jog_move = move;
            progress_.jog_held_because.reset();
        }
        return move;
    }

    /// One tick's step of `move` from the last setpoint, or nothing (the pose held) when the caller's check
    /// or the limiter's would refuse it.
    std::optional<sessions::TrajectorySample> jog_step(const JogMove& move) {
        const kinematics::Mechanism& mechanism = driver_.mechanism();
        sessions::TrajectorySample next = jog_sample_;
        if (move.target == JogMove::Target::kAngle) {
            next.angles_rad[move.index] +=
                move.direction * kinematics::radians(jog_->angular_speed_deg_s) * period_s_;
            next.lengths_m = kinematics::inverse_kinematics_geometric(
                mechanism, kinematics::device_pose(mechanism, next.angles_rad));
        } else {
            next.lengths_m[move.index] += move.direction * jog_->leg_speed_m_s * period_s_;
            kinematics::ForwardKinematicsOptions options;
            options.initial_angles_rad = jog_sample_.angles_rad;
            const kinematics::ForwardKinematicsResult pose =
                kinematics::forward_kinematics(mechanism, next.lengths_m, options);
            if (!pose.converged) {
                return hold_jog_because("no platform pose has those leg lengths (" + pose.failure + ")");
            }
            next.angles_rad = pose.angles_rad;
        }
        if (jog_->check_step) {
            if (std::optional<std::string> refused =
                    jog_->check_step(jog_sample_.angles_rad, next.angles_rad)) {
                return hold_jog_because(*refused);
            }
        }
        if (std::optional<std::string> refused = driver_.preview_setpoint(run_time_s_, next.lengths_m)) {
            return hold_jog_because(*refused);
        }
        next.angular_velocity_rad_s = (next.angles_rad - jog_sample_.angles_rad) / period_s_;
        next.leg_speeds_m_s = (next.lengths_m - jog_sample_.lengths_m) / period_s_;
        return next;
    }

    std::optional<sessions::TrajectorySample> hold_jog_because(const std::string& why) {
        if (held_because_ != why) {
            held_because_ = why;
            note("jog " + describe_jog_move(*moving_) + " held at " +
                 describe_angles(jog_sample_.angles_rad) + ": " + why);
            std::lock_guard lock(progress_mutex_);
            progress_.jog_held_because = why;
        }
        return std::nullopt;
    }

    /// stop() during a jog: hold where the platform is and end. A version 3 device is told to hold there,
    /// so that it does not time out once the host has gone.
    void end_jog(const std::string& why) {
        jog_ending_ = true;
        jog_end_reason_ = why;
        if (state_ != StreamerState::kJogging) {
            event(EventKind::kStop, "jog ended before it started", event_code::kJogEndedBeforeStart);
            halt_device();
            throw RunEnded{RunOutcome::kStopped, why.empty() ? "stopped by the user" : why};
        }
        if (driver_.capabilities().can_hold_in_place()) {
            hold_sequence_ = driver_.hold_in_place();
            return;
        }
        note(
            format("the device (protocol version %d) cannot be told to hold: it halts on its host timeout "
                   "once the host has gone, and needs a reset and a homing move before it moves again",
                   driver_.capabilities().protocol_version));
        finish_jog();
    }

    void step_jog_ending() {
        const bool held = last_feedback_ &&
                          sequence_after(last_feedback_->answered.sequence, *hold_sequence_) &&
                          last_feedback_->state == DeviceState::kReady;
        if (held) {
            finish_jog();
        }
        driver_.heartbeat();
    }

    [[noreturn]] void finish_jog() {
        event(EventKind::kNote, "jog ended at " + describe_angles(jog_sample_.angles_rad),
              event_code::kJogEndedAt,
              {{"psi_deg", event_code::number_arg(kinematics::degrees(jog_sample_.angles_rad[0]))},
               {"theta_deg", event_code::number_arg(kinematics::degrees(jog_sample_.angles_rad[1]))},
               {"phi_deg", event_code::number_arg(kinematics::degrees(jog_sample_.angles_rad[2]))}});
        if (!jog_end_reason_.empty()) {
            throw RunEnded{RunOutcome::kStopped, jog_end_reason_};
        }
        throw RunEnded{RunOutcome::kCompleted, {}};
    }

    static std::string describe_angles(const kinematics::Angles& angles_rad) {
        return format("psi %.1f, theta %.1f, phi %.1f deg", kinematics::degrees(angles_rad[0]),
                      kinematics::degrees(angles_rad[1]), kinematics::degrees(angles_rad[2]));
    }

    // ---- states, events, progress ------------------------------------------------------------------------
    /// A state the clinician should hear of (pausing, resuming, stopping) is logged with `code` and `args`.
    void set_state(StreamerState state, const std::string& why, bool log = true, std::string_view code = {},
                   sessions::EventArgs args = {}) {
        state_ = state;
        if (deferring()) {
            deferred_.push_back({run_time_s_, std::nullopt, state, why});
        } else {
            publish_state(state, why);
        }
        if (log) {
            const EventKind kind = state == StreamerState::kPausing    ? EventKind::kPause
                                   : state == StreamerState::kResuming ? EventKind::kResume
                                   : state == StreamerState::kStopping ? EventKind::kStop
                                                                       : EventKind::kDevice;
            if (kind == EventKind::kDevice) {
                event(kind, streamer_state_name(state) + ": " + why);
            } else {
                event(kind, why, code, std::move(args));
            }
        }
    }

    /// Computed ahead of the host's tick (a queued setpoint's run time): published when its time comes.
    bool deferring() const { return timed_ && run_time_s_ > host_time_s_; }

    void publish_state(StreamerState state, const std::string& why) {
        {
            std::lock_guard lock(progress_mutex_);
            progress_.state = state;
        }
        if (callbacks_.on_state) {
            callbacks_.on_state(state, why);
        }
    }

    void publish_due(double host_s) {
        for (const Deferred& deferred : deferred_) {
            if (deferred.t_s > host_s) {
                continue;
            }
            if (deferred.event) {
                log_.push(*deferred.event);
            }
            if (deferred.state) {
                publish_state(*deferred.state, deferred.why);
            }
        }
        std::erase_if(deferred_, [&](const Deferred& deferred) { return deferred.t_s <= host_s; });
    }

    /// An engineer's note: the device layer's own (EventKind::kDevice), not the clinician's.
    void note(const std::string& message) { event(EventKind::kDevice, message); }
    void warn(const std::string& message) {
        if (++warnings_ <= kMaxWarningEvents) {
            note(warnings_ == kMaxWarningEvents ? message + " (further warnings are counted, not logged)"
                                                : message);
        }
    }
    /// `code` and `args` word it for the clinician (run_event_code.hpp); `message` is its English.
    void event(EventKind kind, const std::string& message, std::string_view code = {},
               sessions::EventArgs args = {}) {
        sessions::RunEvent logged{run_time_s_, kind, message, std::string(code), std::move(args)};
        if (deferring()) {
            deferred_.push_back({run_time_s_, std::move(logged), std::nullopt, {}});
            return;
        }
        log_.push(logged);
    }
    sessions::EventArgs plan_time_arg() const {
        return {{"plan_time_s", event_code::number_arg(plan_time_s_)}};
    }

    /// `cause` is fault_args(): what the clinician reads; `why` is the engineer's account.
    StreamOutcome fault(const std::string& why, sessions::EventArgs cause) {
        run_time_s_ = host_time_s_;  // a fault is the host's news now, whatever was being queued
        halt_device();
        cause["reason"] = why;
        event(EventKind::kFault, why, event_code::kDeviceFault, cause);
        return {RunOutcome::kDeviceFault, why, {}, cause};
    }
    /// The run cannot be played as it was set up: nothing of it was commanded, so nothing is halted, but the
    /// run's events say why (before, only the outcome did, and the store keeps no outcome's reason).
    [[noreturn]] void throw_setup_fault(const std::string& why) {
        sessions::EventArgs cause = fault_args(fault_cause::kSetup);
        cause["reason"] = why;
        event(EventKind::kFault, why, event_code::kDeviceFault, cause);
        throw RunEnded{RunOutcome::kDeviceFault, why, cause};
    }
    [[noreturn]] void throw_fault(const std::string& why, sessions::EventArgs cause) {
        const StreamOutcome faulted = fault(why, std::move(cause));
        throw RunEnded{RunOutcome::kDeviceFault, why, faulted.fault};
    }
    /// What the judge refused in an answer, as the clinician should hear it: the device's own latched
    /// faults when it reports some, its halt, or an answer the host cannot believe.
    static sessions::EventArgs judged_cause(const Feedback& feedback) {
        if (feedback.fault_bits != 0) {
            return fault_args(fault_cause::kDeviceFaults,
                              {{"fault_bits", describe_fault_bits(feedback.fault_bits)}});
        }
        if (is_halted(feedback.state)) {
            return fault_args(fault_cause::kDeviceHalted);
        }
        return fault_args(fault_cause::kDeviceAnswer);
    }

    void publish_progress(Clock::time_point now) {
        if (!callbacks_.on_progress || now - last_progress_ < options_.progress_interval) {
            return;
        }
        last_progress_ = now;
        callbacks_.on_progress(progress());
    }

    Driver& driver_;
    const sessions::Trajectory& trajectory_;
    const JogSettings* jog_;  // a jog's settings; null for a plan
    RunLog& log_;
    const StreamerOptions& options_;
    const StreamerCallbacks& callbacks_;
    TrajectoryCursor cursor_;
    double period_s_;
    Pacer pacer_;
    Watchdog watchdog_;
    MeasuredPoses poses_;
    std::optional<FeedbackJudge> judge_;    // from connect on, when the stroke is known
    std::optional<HaltConfirmation> halt_;  // the last halt sent, until the device confirms it
    bool connected_once_ = false;           // the driver connected in this run
    double tracking_bound_m_ = 0.0;         // set at connect (set_tracking_bound)
    MotionFollowing following_;
    CorruptedLines corrupted_lines_;
    std::atomic<unsigned> commands_{0};
    std::atomic<bool> stopped_by_program_{false};  // the emergency stop asked is the program's
    mutable std::mutex progress_mutex_;
    StreamProgress progress_;

    StreamerState state_ = StreamerState::kIdle;
    double run_time_s_ = 0.0;
    double plan_time_s_ = 0.0;
    /// The speed override in force, and the one asked for from another thread.
    double speed_;
    std::atomic<double> requested_speed_;
    /// The playback rate (plan seconds per session second): speed_ while playing, less during a ramp.
    double rate_;
    RateRamp ramp_;
    bool plan_finished_ = false;
    std::optional<Glide> glide_;
    double glide_started_s_ = 0.0;
    std::uint32_t home_sequence_ = 0;
    double homing_started_s_ = 0.0;
    std::optional<Feedback> last_feedback_;
    sessions::TrajectorySample last_commanded_;
    std::int64_t next_sample_sequence_ = 0;
    std::int64_t stale_since_answer_ = 0;
    int warnings_ = 0;
    bool judge_lateness_ = true;
    bool log_failure_noted_ = false;
    std::string stop_reason_;
    // The stop reason as the clinician's words: Stop pressed, unless the log failed.
    std::string_view stop_code_ = event_code::kStoppedByUser;
    sessions::EventArgs stop_args_;
    Clock::time_point last_progress_{};

    // A jog.
    std::mutex jog_mutex_;
    std::optional<JogMove> held_move_;  // what the controls hold, set from another thread
    Clock::time_point held_until_{};
    std::optional<JogMove> moving_;  // what this thread moves
    std::optional<std::string> held_because_;
    sessions::TrajectorySample jog_sample_;
    std::optional<std::uint32_t> hold_sequence_;  // the hold frame sent, until its answer
    bool jog_ending_ = false;
    std::string jog_end_reason_;

    // Protocol version 2.
    bool timed_ = false;
    double lead_s_ = 0.0;
    double host_time_s_ = 0.0;  // this tick's run time; run_time_s_ is the setpoint's being computed
    std::int64_t host_tick_ = 0;
    std::int64_t playhead_tick_ = 0;  // the tick of the next setpoint to queue
    std::int64_t lead_ticks_ = 0;
    std::vector<Deferred> deferred_;  // events and state changes computed ahead, published when due
    bool sending_last_ = false;
    std::optional<Final> final_;
    bool final_settled_ = false;  // an answer at or after the last setpoint's time said it holds there
    ClockSync clock_;
    std::optional<double> schedule_offset_s_;
    std::deque<Scheduled> schedule_;
    std::size_t logged_ = 0;  // how many of schedule_ (from the front) have been logged
    double next_clock_note_s_ = 0.0;
};

Streamer::Streamer(Driver& driver, sessions::Trajectory trajectory, RunLog& log, StreamerOptions options,
                   StreamerCallbacks callbacks)
    : driver_(driver),
      trajectory_(std::move(trajectory)),
      log_(log),
      options_(options),
      callbacks_(std::move(callbacks)),
      run_(std::make_unique<Run>(driver_, trajectory_, nullptr, log_, options_, callbacks_)) {}

namespace {
sessions::Trajectory jog_ticks(double rate_hz) {
    sessions::Trajectory ticks;  // no samples: only the rate the jog is paced at
    ticks.rate_hz = rate_hz;
    return ticks;
}
}  // namespace

Streamer::Streamer(Driver& driver, JogSettings jog, RunLog& log, StreamerOptions options,
                   StreamerCallbacks callbacks)
    : driver_(driver),
      trajectory_(jog_ticks(jog.rate_hz)),
      jog_(std::move(jog)),
      log_(log),
      options_(options),
      callbacks_(std::move(callbacks)),
      run_(std::make_unique<Run>(driver_, trajectory_, &*jog_, log_, options_, callbacks_)) {}

Streamer::~Streamer() {
    if (thread_) {
        if (!finished_) {
            run_->request_program_stop();
        }
        thread_->wait();
    }
}

void Streamer::start() {
    if (thread_) {
        return;
    }
    // A QThread, not a std::thread: QSerialPort needs a Qt thread to live on.
    thread_.reset(QThread::create([this] { thread_main(); }));
    thread_->start(QThread::TimeCriticalPriority);
}

void Streamer::thread_main() {
    StreamOutcome outcome = run_->execute();
    {
        std::lock_guard lock(mutex_);
        outcome_ = outcome;
    }
    finished_ = true;
    if (callbacks_.on_finished) {
        callbacks_.on_finished(outcome);
    }
}

void Streamer::pause() {
    run_->request(kPause);
}
void Streamer::resume() {
    run_->request(kResume);
}
void Streamer::stop() {
    run_->request(kStop);
}
void Streamer::emergency_stop(StopBy by) {
    if (by == StopBy::kProgram) {
        run_->request_program_stop();
    } else {
        run_->request(kEmergencyStop);
    }
}
bool Streamer::set_speed(double fraction) {
    if (!is_valid_speed_fraction(fraction)) {
        return false;
    }
    run_->request_speed(fraction);
    return true;
}

bool Streamer::jog(const JogMove& move) {
    if (!jog_ || !is_valid_jog_move(move)) {
        return false;
    }
    run_->hold_jog(move);
    return true;
}

void Streamer::end_jog_move() {
    if (jog_) {
        run_->release_jog();
    }
}

bool is_valid_speed_fraction(double fraction) {
    return std::isfinite(fraction) && fraction >= kMinSpeedFraction && fraction <= kMaxSpeedFraction;
}

StreamProgress Streamer::progress() const {
    return run_->progress();
}

StreamOutcome Streamer::wait() {
    if (thread_) {
        thread_->wait();
    }
    std::lock_guard lock(mutex_);
    return outcome_.value_or(
        StreamOutcome{sessions::RunOutcome::kStopped, "the run was never started", {}, {}});
}

}  // namespace talus::device
