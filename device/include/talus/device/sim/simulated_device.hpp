#pragma once
// The device side of the talus line protocol over simulated actuators: what a platform's firmware does,
// without the hardware. Bytes in, bytes out, on a clock the owner supplies (device seconds), so the same
// object runs inside talus-devsim on a pseudo-terminal and in-process behind a LoopbackLink.
//
// The firmware keeps its own safety: it refuses setpoints outside its stroke or above its speed, and it halts
// and latches a host-timeout fault when the host goes quiet while the platform moves.
//
// Its output waits in a bounded buffer (kMaxPendingOutputBytes, like a UART's transmit buffer): what does
// not fit is dropped and counted, so a flood cannot grow memory on either side of the link.
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "talus/device/protocol/device_status.hpp"
#include "talus/device/protocol/line_framer.hpp"
#include "talus/device/protocol/protocol_frames.hpp"
#include "talus/device/sim/simulated_actuators.hpp"
#include "talus/device/sim/simulated_faults.hpp"
#include "talus/device/sim/timed_queue.hpp"

namespace talus::device {

struct SimulatedDeviceConfig {
    ActuatorModel actuators;
    kinematics::LegLengths home_lengths_m = kinematics::LegLengths::Zero();
    /// Where the legs are at power-on, before homing.
    std::optional<kinematics::LegLengths> power_on_lengths_m;
    double max_rate_hz = 500.0;
    double homing_speed_fraction = 0.5;
    /// Halts and latches kHostTimeout when no valid frame arrives for this long while homing or moving.
    double host_timeout_s = 0.5;
    std::string firmware = "talus-devsim 2";
    /// The protocol version announced in the capabilities frame: 3 also releases an emergency stop in place,
    /// 2 executes timed setpoints from a queue, 1 is a device that only knows setpoints to reach at once.
    int protocol_version = 3;
    /// Version 2: timed setpoints the queue holds (announced as is, so a test can make the device announce
    /// an absurd depth), and how often the device interpolates it.
    std::int64_t queue_depth = 256;
    double control_rate_hz = 1000.0;
    /// After an underrun the legs slow from the last segment's speed to a hold at this deceleration.
    double underrun_deceleration_m_s2 = 1.0;
    /// Keeps what the actuators executed at every control tick, for take_executed().
    bool record_execution = false;
    /// How fast the device's own clock runs against the host's, in parts per million (positive: fast), as
    /// a crystal off its nominal frequency. The owner applies it (LoopbackLink): the device's whole time
    /// base, its time stamps and the times it executes its queue at, runs at that rate.
    double clock_rate_ppm = 0.0;
    /// Added to every TIME_US stamp the device sends, not to the clock it executes its queue on: a lie for
    /// the host's tests (a clock near the top of its 64-bit range); with it, timed setpoints mean nothing.
    double time_stamp_offset_s = 0.0;
};

/// Where the actuators were at one control tick: what talus-devsim --record writes.
struct ExecutedSample {
    std::int64_t time_us = 0;
    protocol::Micrometres lengths_um{};
};

class SimulatedDevice {
  public:
    static constexpr std::size_t kMaxPendingOutputBytes = 64 * 1024;
    /// The flood lie's rate, in lines per device second.
    static constexpr double kFloodLinesPerSecond = 200'000.0;

    SimulatedDevice(SimulatedDeviceConfig config, double now_s);

    /// Bytes from the host, arrived at device time now_s.
    void receive(std::string_view bytes, double now_s);
    /// Moves the simulation on to now_s (actuators, host timeout, scheduled faults).
    void advance(double now_s);
    /// The reply bytes due by now_s (replies are late when a delay fault is on), whole lines, at most
    /// max_bytes of them (the rest stays queued).
    std::string take_output(double now_s, std::size_t max_bytes = kMaxPendingOutputBytes);

    /// Injects a fault now.
    void inject(SimulatedFaultKind kind, double argument);
    /// Injects a fault at_s device seconds after the first setpoint.
    void schedule(const ScheduledFault& fault) { scheduled_.push_back(fault); }
    /// True once a disconnect fault fired: the owner closes the link.
    bool disconnected() const { return disconnected_; }

    DeviceState state() const { return state_; }
    std::uint32_t fault_bits() const { return fault_bits_; }
    const SimulatedActuators& actuators() const { return actuators_; }
    std::uint32_t last_sequence() const { return last_sequence_; }
    std::size_t setpoints_received() const { return setpoints_received_; }
    std::size_t bad_frames_received() const { return bad_frames_received_; }
    /// Bytes queued for the host, and lines dropped because the queue was full.
    std::size_t pending_output_bytes() const { return pending_output_bytes_; }
    std::size_t replies_dropped() const { return replies_dropped_; }
    /// What the actuators executed at each control tick since the last call (record_execution only).
    std::vector<ExecutedSample> take_executed();
    const TimedQueue& queue() const { return queue_; }
    /// Human-readable lines about what happened (faults, state changes), for talus-devsim's log.
    std::vector<std::string> take_log();

  private:
    void handle_line(std::string_view line, double now_s);
    void handle_frame(const protocol::Frame& frame, double now_s);
    void handle_setpoint(const protocol::SetpointFrame& frame, double now_s);
    void handle_timed_setpoint(const protocol::TimedSetpointFrame& frame, double now_s);
    /// A setpoint of either kind taken: counted, the device moving, and answered with feedback.
    void accept_setpoint(std::uint32_t sequence, double now_s, const char* moving_because);
    void handle_cut(const protocol::CutFrame& frame, double now_s);
    /// Refuses (halting, with the fault latched, and an X LIMIT answer) lengths outside the stroke or a
    /// step from from_m faster than the firmware allows over dt_s; true when they may be executed.
    bool lengths_allowed(std::uint32_t sequence, const kinematics::LegLengths& target_m,
                         const kinematics::LegLengths& from_m, double dt_s, double now_s);
    bool accepts_setpoints(std::uint32_t sequence, double now_s);
    /// One control tick at device time tick_s: the queue's command for the interval that follows.
    void control_tick(double tick_s);
    void decelerate(double dt_s);
    void halt_motion();
    void halt_with_fault(std::uint32_t bit, const std::string& why);
    void set_state(DeviceState state, const std::string& why);
    /// Version 3: hold where the legs are, out of a motion of setpoints or of an emergency stop made while
    /// homed with no latched fault.
    void handle_hold(std::uint32_t sequence, double now_s);
    void reply_feedback(std::uint32_t acknowledged, double now_s, bool answers_setpoint = false);
    void flood(double now_s);
    void reply_error(std::uint32_t acknowledged, const std::string& code, const std::string& text,
                     double now_s);
    void queue(std::string line, double now_s);
    void fire_scheduled_faults(double now_s);

    struct PendingReply {
        double due_s;
        std::string line;
    };

    SimulatedDeviceConfig config_;
    SimulatedActuators actuators_;
    LineFramer framer_;
    DeviceState state_ = DeviceState::kIdle;
    std::uint32_t fault_bits_ = 0;
    /// The emergency stop in force came while the platform was homed (ready or moving): releasable.
    bool homed_when_stopped_ = false;
    std::uint32_t last_sequence_ = 0;
    bool session_open_ = false;
    double now_s_ = 0.0;
    double control_period_s_ = 0.001;
    double next_tick_s_ = 0.0;
    TimedQueue queue_;
    /// After an underrun: the legs' speed as they slow to a hold.
    std::optional<kinematics::LegLengths> decelerating_m_s_;
    std::vector<ExecutedSample> executed_;
    double last_valid_frame_s_ = 0.0;
    std::optional<double> motion_started_s_;
    std::optional<protocol::SetpointFrame> previous_setpoint_;
    std::vector<ScheduledFault> scheduled_;
    std::deque<PendingReply> replies_;
    std::vector<std::string> log_;
    bool silent_ = false;
    bool garble_ = false;
    bool disconnected_ = false;
    double reply_delay_s_ = 0.0;
    /// The lies (SimulatedFaultKind) told in every feedback frame once injected.
    struct Lies {
        bool ack_ahead = false;
        std::optional<std::uint32_t> stale_ack;
        std::optional<double> flood_from_s;
        std::int64_t flooded_lines = 0;
        int skip_every_setpoint = 0;
        std::size_t setpoints_answered = 0;
        bool fault_bits_while_moving = false;
        std::optional<double> clock_backwards_from_s;
        double clock_jump_s = 0.0;
        bool absurd_lengths = false;
        bool ignore_stop = false;
        bool mute_stop = false;
        double length_offset_m = 0.0;
        int garble_every_line = 0;
        std::int64_t lines_sent = 0;
    };
    Lies lies_;
    std::uint32_t last_acknowledged_ = 0;
    std::string last_feedback_line_;
    std::size_t pending_output_bytes_ = 0;
    std::size_t replies_dropped_ = 0;
    std::size_t setpoints_received_ = 0;
    std::size_t bad_frames_received_ = 0;
    int consecutive_bad_frames_ = 0;
};

}  // namespace talus::device
