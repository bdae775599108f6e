#include "talus/device/sim/simulated_device.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "talus/device/protocol/frame_codec.hpp"
#include "talus/device/protocol/micrometres.hpp"
#include "talus/device/protocol/sequence_numbers.hpp"
#include "text_format.hpp"

namespace talus::device {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

constexpr double kHomedTolerance_m = 10e-6;
/// The firmware's own speed check is a little looser than the host's, so the host's limiter trips first.
constexpr double kFirmwareSpeedAllowance = 1.1;
constexpr double kFirstStepWindow_s = 0.05;
/// Corrupted host frames in a row that make the firmware stop trusting the link while it moves.
constexpr int kMaxConsecutiveBadFrames = 5;
/// The queue the simulator really allocates, whatever depth it is told to announce.
constexpr std::int64_t kMaxRealQueueDepth = 1 << 16;

using detail::format;

}  // namespace

SimulatedDevice::SimulatedDevice(SimulatedDeviceConfig config, double now_s)
    : config_(std::move(config)),
      actuators_(config_.actuators, config_.power_on_lengths_m.value_or(config_.home_lengths_m)),
      framer_(protocol::kMaxFrameBytes),
      now_s_(now_s),
      control_period_s_(1.0 / config_.control_rate_hz),
      next_tick_s_(now_s),
      queue_(static_cast<std::size_t>(std::clamp<std::int64_t>(config_.queue_depth, 0, kMaxRealQueueDepth))),
      last_valid_frame_s_(now_s) {}

void SimulatedDevice::receive(std::string_view bytes, double now_s) {
    advance(now_s);
    for (const std::string& line : framer_.feed(bytes)) {
        handle_line(line, now_s);
    }
}

void SimulatedDevice::advance(double now_s) {
    // The device's control loop: every tick on its own clock, however long since the last call.
    while (next_tick_s_ <= now_s) {
        if (next_tick_s_ > now_s_) {
            actuators_.advance(next_tick_s_ - now_s_);
            now_s_ = next_tick_s_;
        }
        control_tick(next_tick_s_);
        next_tick_s_ += control_period_s_;
    }
    if (now_s > now_s_) {
        actuators_.advance(now_s - now_s_);
        now_s_ = now_s;
    }
    if (state_ == DeviceState::kHoming && actuators_.at_targets(kHomedTolerance_m)) {
        actuators_.set_speed_fraction(1.0);
        set_state(DeviceState::kReady, "homed");
    }
    if ((state_ == DeviceState::kHoming || state_ == DeviceState::kMoving) &&
        now_s - last_valid_frame_s_ > config_.host_timeout_s) {
        halt_with_fault(fault_bit::kHostTimeout, format("no frame from the host for %.3f s while moving",
                                                        now_s - last_valid_frame_s_));
    }
    fire_scheduled_faults(now_s);
    flood(now_s);
}

void SimulatedDevice::control_tick(double tick_s) {
    if (config_.record_execution) {
        executed_.push_back({to_microseconds(tick_s), lengths_to_micrometres(actuators_.positions_m())});
    }
    if (decelerating_m_s_) {
        decelerate(control_period_s_);
        return;
    }
    if (!queue_.active() || state_ != DeviceState::kMoving) {
        return;
    }
    // The command for the end of the coming interval: an ideal drive is there when the next tick comes.
    const TimedQueue::Command command = queue_.at(tick_s + control_period_s_);
    switch (command.kind) {
        case TimedQueue::Command::Kind::kFollow:
        case TimedQueue::Command::Kind::kEnded:
            actuators_.set_targets(command.lengths_m);
            if (command.kind == TimedQueue::Command::Kind::kEnded) {
                queue_.clear();
                set_state(DeviceState::kReady, "the queued motion ended: holding");
            }
            return;
        case TimedQueue::Command::Kind::kDry:
            // The host went quiet mid-motion: neither jump nor freeze, slow down along the way it was going.
            actuators_.set_targets(command.lengths_m);
            decelerating_m_s_ = command.velocity_m_s;
            queue_.clear();
            fault_bits_ |= fault_bit::kQueueUnderrun;
            set_state(DeviceState::kFaulted,
                      format("fault queue_underrun: the queue ran dry at %.6f s; decelerating to a hold",
                             tick_s + control_period_s_));
            return;
        case TimedQueue::Command::Kind::kIdle:
        case TimedQueue::Command::Kind::kWait:
            return;
    }
}

void SimulatedDevice::decelerate(double dt_s) {
    kinematics::LegLengths& velocity_m_s = *decelerating_m_s_;
    const double speed_m_s = velocity_m_s.cwiseAbs().maxCoeff();
    const double slower_m_s = std::max(0.0, speed_m_s - config_.underrun_deceleration_m_s2 * dt_s);
    if (slower_m_s <= 0.0) {
        decelerating_m_s_.reset();
        actuators_.halt();
        log_.push_back("held after the underrun");
        return;
    }
    velocity_m_s *= slower_m_s / speed_m_s;
    actuators_.set_targets(actuators_.targets_m() + velocity_m_s * dt_s);
}

void SimulatedDevice::halt_motion() {
    actuators_.halt();
    queue_.clear();
    decelerating_m_s_.reset();
    previous_setpoint_.reset();
}

std::vector<ExecutedSample> SimulatedDevice::take_executed() {
    return std::exchange(executed_, {});
}

void SimulatedDevice::fire_scheduled_faults(double now_s) {
    if (!motion_started_s_) {
        return;
    }
    for (auto it = scheduled_.begin(); it != scheduled_.end();) {
        if (now_s - *motion_started_s_ >= it->at_s) {
            inject(it->kind, it->argument);
            it = scheduled_.erase(it);
        } else {
            ++it;
        }
    }
}

void SimulatedDevice::inject(SimulatedFaultKind kind, double argument) {
    log_.push_back(format("injected fault %s (%g)", fault_kind_name(kind).c_str(), argument));
    switch (kind) {
        case SimulatedFaultKind::kStall:
            actuators_.stall(static_cast<int>(argument) - 1);
            break;
        case SimulatedFaultKind::kSilence:
            silent_ = true;
            break;
        case SimulatedFaultKind::kGarble:
            garble_ = true;
            break;
        case SimulatedFaultKind::kDrift:
            actuators_.drift(0, argument);
            break;
        case SimulatedFaultKind::kDelay:
            reply_delay_s_ = argument;
            break;
        case SimulatedFaultKind::kDisconnect:
            disconnected_ = true;
            break;
        case SimulatedFaultKind::kAckAhead:
            lies_.ack_ahead = true;
            break;
        case SimulatedFaultKind::kAckStale:
            lies_.stale_ack = last_acknowledged_;
            break;
        case SimulatedFaultKind::kFlood:
            lies_.flood_from_s = now_s_;
            break;
        case SimulatedFaultKind::kSkipSetpoints:
            lies_.skip_every_setpoint = static_cast<int>(argument);
            break;
        case SimulatedFaultKind::kFaultBitsWhileMoving:
            lies_.fault_bits_while_moving = true;
            break;
        case SimulatedFaultKind::kClockBackwards:
            lies_.clock_backwards_from_s = now_s_;
            break;
        case SimulatedFaultKind::kClockJump:
            lies_.clock_jump_s += argument;
            break;
        case SimulatedFaultKind::kAbsurdLengths:
            lies_.absurd_lengths = true;
            break;
        case SimulatedFaultKind::kIgnoreStop:
            lies_.ignore_stop = true;
            break;
        case SimulatedFaultKind::kMuteStop:
            lies_.mute_stop = true;
            break;
        case SimulatedFaultKind::kFreeze:
            actuators_.freeze();
            break;
        case SimulatedFaultKind::kOffsetLength:
            lies_.length_offset_m += argument;
            break;
        case SimulatedFaultKind::kGarbleEvery:
            lies_.garble_every_line = static_cast<int>(argument);
            break;
    }
}

void SimulatedDevice::flood(double now_s) {
    if (!lies_.flood_from_s || last_feedback_line_.empty() || silent_ || disconnected_) {
        return;
    }
    const auto due = static_cast<std::int64_t>((now_s - *lies_.flood_from_s) * kFloodLinesPerSecond);
    for (; lies_.flooded_lines < due && pending_output_bytes_ < kMaxPendingOutputBytes;
         ++lies_.flooded_lines) {
        queue(last_feedback_line_, now_s);
    }
    lies_.flooded_lines = due;  // what did not fit is lost, as on a line that cannot keep up
}

std::string SimulatedDevice::take_output(double now_s, std::size_t max_bytes) {
    std::string bytes;
    while (!replies_.empty() && replies_.front().due_s <= now_s &&
           bytes.size() + replies_.front().line.size() <= max_bytes) {
        bytes += replies_.front().line;
        pending_output_bytes_ -= replies_.front().line.size();
        replies_.pop_front();
    }
    return bytes;
}

std::vector<std::string> SimulatedDevice::take_log() {
    return std::exchange(log_, {});
}

void SimulatedDevice::handle_line(std::string_view line, double now_s) {
    const protocol::DecodeResult decoded = protocol::decode(line);
    if (!decoded.frame) {
        ++bad_frames_received_;
        if (++consecutive_bad_frames_ >= kMaxConsecutiveBadFrames &&
            (state_ == DeviceState::kMoving || state_ == DeviceState::kHoming)) {
            halt_with_fault(fault_bit::kBadFrames, std::to_string(consecutive_bad_frames_) +
                                                       " corrupted frames in a row from the host");
        }
        const char* code = decoded.error == protocol::DecodeError::kChecksum      ? "CRC"
                           : decoded.error == protocol::DecodeError::kUnknownType ? "TYPE"
                                                                                  : "FORMAT";
        reply_error(last_sequence_, code, decoded.message, now_s);
        return;
    }
    consecutive_bad_frames_ = 0;
    handle_frame(*decoded.frame, now_s);
}

void SimulatedDevice::handle_frame(const protocol::Frame& frame, double now_s) {
    const std::uint32_t sequence = std::visit(Overloaded{[](const auto& f) -> std::uint32_t {
                                                  if constexpr (requires { f.sequence; }) {
                                                      return f.sequence;
                                                  } else {
                                                      return 0;
                                                  }
                                              }},
                                              frame);
    const bool is_query = std::holds_alternative<protocol::QueryFrame>(frame);
    const bool is_stop = std::holds_alternative<protocol::EmergencyStopFrame>(frame);
    // An emergency stop is obeyed whatever its sequence number; a query opens a new session.
    if (!is_query && !is_stop && session_open_ && !sequence_after(sequence, last_sequence_)) {
        reply_error(sequence, "SEQ", format("sequence %u does not follow %u", sequence, last_sequence_),
                    now_s);
        return;
    }
    last_sequence_ = sequence;
    last_valid_frame_s_ = now_s;
    std::visit(
        Overloaded{
            [&](const protocol::QueryFrame&) {
                session_open_ = true;
                protocol::CapabilitiesFrame answer;
                answer.acknowledged = sequence;
                answer.max_rate_hz = std::llround(config_.max_rate_hz);
                answer.stroke_min_um = to_micrometres(config_.actuators.stroke_min_m);
                answer.stroke_max_um = to_micrometres(config_.actuators.stroke_max_m);
                answer.max_speed_um_s = to_micrometres(config_.actuators.max_speed_m_s);
                answer.home_um = lengths_to_micrometres(config_.home_lengths_m);
                answer.firmware = config_.firmware;
                answer.version = config_.protocol_version;
                answer.queue_depth = config_.queue_depth;
                answer.control_rate_hz = std::llround(config_.control_rate_hz);
                queue(protocol::encode(answer), now_s);
            },
            [&](const protocol::HomeFrame&) {
                if (is_halted(state_)) {
                    reply_error(sequence, "STATE", "halted: send R (reset) before H (home)", now_s);
                    return;
                }
                halt_motion();
                actuators_.set_speed_fraction(config_.homing_speed_fraction);
                actuators_.set_targets(config_.home_lengths_m);
                set_state(DeviceState::kHoming, "homing");
                reply_feedback(sequence, now_s);
            },
            [&](const protocol::SetpointFrame& f) { handle_setpoint(f, now_s); },
            [&](const protocol::TimedSetpointFrame& f) { handle_timed_setpoint(f, now_s); },
            [&](const protocol::CutFrame& f) { handle_cut(f, now_s); },
            [&](const protocol::HeartbeatFrame&) { reply_feedback(sequence, now_s); },
            [&](const protocol::EmergencyStopFrame&) {
                if (lies_.mute_stop) {
                    return;  // a firmware that drops the stop: the legs go on
                }
                if (lies_.ignore_stop) {
                    reply_feedback(sequence, now_s);  // "moving", and moving
                    return;
                }
                // A homed platform stopped where it stood still knows where its legs are: it may be released
                // there. One stopped while homing (or before) may not.
                if (state_ != DeviceState::kEmergencyStopped) {
                    homed_when_stopped_ = state_ == DeviceState::kReady || state_ == DeviceState::kMoving;
                }
                halt_motion();  // the queue too: nothing queued may move the legs after an emergency stop
                set_state(DeviceState::kEmergencyStopped, "emergency stop from the host");
                reply_feedback(sequence, now_s);
            },
            [&](const protocol::HoldFrame&) { handle_hold(sequence, now_s); },
            [&](const protocol::ResetFrame&) {
                homed_when_stopped_ = false;
                fault_bits_ = 0;
                halt_motion();
                set_state(DeviceState::kIdle, "reset: faults cleared, home needed");
                reply_feedback(sequence, now_s);
            },
            [&](const auto&) { reply_error(sequence, "TYPE", "a device frame sent to the device", now_s); },
        },
        frame);
}

void SimulatedDevice::handle_hold(std::uint32_t sequence, double now_s) {
    if (config_.protocol_version < protocol::kHoldInPlaceVersion) {
        reply_error(sequence, "TYPE", "hold needs protocol version 3", now_s);
        return;
    }
    switch (state_) {
        case DeviceState::kReady:
            break;
        case DeviceState::kMoving:
            if (queue_.active()) {
                reply_error(sequence, "STATE", "a timed motion is queued: it ends at its last setpoint",
                            now_s);
                return;
            }
            // The legs finish the way to the last setpoint and hold there; no host timeout from here.
            set_state(DeviceState::kReady, "the host ended the motion: holding at the last setpoint");
            break;
        case DeviceState::kEmergencyStopped:
            if (fault_bits_ != 0 || !homed_when_stopped_) {
                reply_error(sequence, "STATE",
                            fault_bits_ != 0 ? "faults latched: send R (reset) and H (home)"
                                             : "stopped before it was homed: send R (reset) and H (home)",
                            now_s);
                return;
            }
            homed_when_stopped_ = false;
            set_state(DeviceState::kReady, "emergency stop released: holding where the legs are");
            break;
        default:
            reply_error(sequence, "STATE",
                        state_ == DeviceState::kIdle     ? "not homed: send H (home) first"
                        : state_ == DeviceState::kHoming ? "still homing"
                                                         : "faults latched: send R (reset) and H (home)",
                        now_s);
            return;
    }
    previous_setpoint_.reset();
    reply_feedback(sequence, now_s);
}

bool SimulatedDevice::accepts_setpoints(std::uint32_t sequence, double now_s) {
    if (state_ == DeviceState::kReady || state_ == DeviceState::kMoving) {
        return true;
    }
    reply_error(sequence, "STATE",
                state_ == DeviceState::kIdle     ? "not homed: send H (home) first"
                : state_ == DeviceState::kHoming ? "still homing"
                                                 : "halted: send R (reset) and H (home) first",
                now_s);
    return false;
}

bool SimulatedDevice::lengths_allowed(std::uint32_t sequence, const kinematics::LegLengths& target_m,
                                      const kinematics::LegLengths& from_m, double dt_s, double now_s) {
    const ActuatorModel& model = config_.actuators;
    for (int leg = 0; leg < 3; ++leg) {
        if (target_m[leg] < model.stroke_min_m || target_m[leg] > model.stroke_max_m) {
            const std::string why =
                format("leg %d setpoint %.6f m outside the stroke", leg + 1, target_m[leg]);
            halt_with_fault(fault_bit::kStrokeLimit, why);
            reply_error(sequence, "LIMIT", why, now_s);
            return false;
        }
    }
    const double allowed_m_s = model.max_speed_m_s * kFirmwareSpeedAllowance;
    const double step_m = (target_m - from_m).cwiseAbs().maxCoeff();
    if (!(dt_s > 0.0) || step_m > allowed_m_s * dt_s) {
        const std::string why = format("setpoint %u asks for %.6f m in %.6f s", sequence, step_m, dt_s);
        halt_with_fault(fault_bit::kSpeedLimit, why);
        reply_error(sequence, "LIMIT", why, now_s);
        return false;
    }
    return true;
}

void SimulatedDevice::handle_setpoint(const protocol::SetpointFrame& frame, double now_s) {
    if (!accepts_setpoints(frame.sequence, now_s)) {
        return;
    }
    if (queue_.active()) {
        reply_error(frame.sequence, "STATE", "timed setpoints are queued: an S frame cannot join them",
                    now_s);
        return;
    }
    const bool first = !previous_setpoint_;
    const kinematics::LegLengths target_m = lengths_from_micrometres(frame.lengths_um);
    const kinematics::LegLengths from_m =
        first ? actuators_.positions_m() : lengths_from_micrometres(previous_setpoint_->lengths_um);
    const double dt_s =
        first ? kFirstStepWindow_s : from_microseconds(frame.time_us - previous_setpoint_->time_us);
    if (!lengths_allowed(frame.sequence, target_m, from_m, dt_s, now_s)) {
        return;
    }
    previous_setpoint_ = frame;
    actuators_.set_targets(target_m);
    accept_setpoint(frame.sequence, now_s, "following setpoints");
}

void SimulatedDevice::accept_setpoint(std::uint32_t sequence, double now_s, const char* moving_because) {
    ++setpoints_received_;
    if (!motion_started_s_) {
        motion_started_s_ = now_s;
    }
    if (state_ != DeviceState::kMoving) {
        set_state(DeviceState::kMoving, moving_because);
    }
    reply_feedback(sequence, now_s, true);
}

void SimulatedDevice::handle_timed_setpoint(const protocol::TimedSetpointFrame& frame, double now_s) {
    if (config_.protocol_version < protocol::kTimedQueueVersion) {
        reply_error(frame.sequence, "TYPE", "unknown frame type 'T'", now_s);
        return;
    }
    if (!accepts_setpoints(frame.sequence, now_s)) {
        return;
    }
    if (previous_setpoint_ && !queue_.active()) {
        reply_error(frame.sequence, "STATE", "following S frames: a timed setpoint cannot join them", now_s);
        return;
    }
    const QueuedSetpoint setpoint{from_microseconds(frame.time_us),
                                  lengths_from_micrometres(frame.lengths_um), frame.last};
    if (const std::optional<std::string> refused = queue_.refusal(setpoint, now_s)) {
        halt_with_fault(fault_bit::kQueueRejected, *refused);
        reply_error(frame.sequence, "LIMIT", *refused, now_s);
        return;
    }
    // The firmware's own speed check, between queued neighbours (the first from where the legs are).
    const QueuedSetpoint* before = queue_.latest();
    const kinematics::LegLengths from_m = before ? before->lengths_m : actuators_.positions_m();
    const double dt_s =
        before ? setpoint.time_s - before->time_s : std::max(setpoint.time_s - now_s, kFirstStepWindow_s);
    if (!lengths_allowed(frame.sequence, setpoint.lengths_m, from_m, dt_s, now_s)) {
        return;
    }
    queue_.push(setpoint);
    accept_setpoint(frame.sequence, now_s, "executing queued setpoints");
}

void SimulatedDevice::handle_cut(const protocol::CutFrame& frame, double now_s) {
    if (config_.protocol_version < protocol::kTimedQueueVersion) {
        reply_error(frame.sequence, "TYPE", "unknown frame type 'K'", now_s);
        return;
    }
    if (const std::optional<std::string> refused =
            queue_.cut_after(from_microseconds(frame.after_us), now_s)) {
        halt_with_fault(fault_bit::kQueueRejected, *refused);
        reply_error(frame.sequence, "LIMIT", *refused, now_s);
        return;
    }
    reply_feedback(frame.sequence, now_s);
}

void SimulatedDevice::halt_with_fault(std::uint32_t bit, const std::string& why) {
    halt_motion();
    fault_bits_ |= bit;
    set_state(DeviceState::kFaulted, "fault " + describe_fault_bits(bit) + ": " + why);
}

void SimulatedDevice::set_state(DeviceState state, const std::string& why) {
    if (state != state_) {
        log_.push_back(state_name(state_) + " -> " + state_name(state) + " (" + why + ")");
        state_ = state;
    }
}

void SimulatedDevice::reply_feedback(std::uint32_t acknowledged, double now_s, bool answers_setpoint) {
    if (answers_setpoint && lies_.skip_every_setpoint > 0 &&
        ++lies_.setpoints_answered % static_cast<std::size_t>(lies_.skip_every_setpoint) == 0) {
        return;
    }
    protocol::FeedbackFrame feedback;
    feedback.acknowledged = lies_.stale_ack ? *lies_.stale_ack : acknowledged + (lies_.ack_ahead ? 1 : 0);
    double time_s = now_s + lies_.clock_jump_s;
    if (lies_.clock_backwards_from_s) {
        time_s -= 2.0 * (now_s - *lies_.clock_backwards_from_s);
    }
    // The offset in whole microseconds, added as an integer: near 2^63 us a double cannot hold the stamp.
    feedback.time_us = to_microseconds(time_s) + std::llround(config_.time_stamp_offset_s * 1e6);
    feedback.measured_um = lengths_to_micrometres(actuators_.measured_m());
    if (lies_.absurd_lengths) {
        feedback.measured_um[0] = 10'000'000;
    }
    feedback.measured_um[0] += to_micrometres(lies_.length_offset_m);
    feedback.state = static_cast<char>(state_);
    feedback.faults = fault_bits_ | (lies_.fault_bits_while_moving ? fault_bit::kActuatorStall : 0u);
    last_acknowledged_ = acknowledged;
    last_feedback_line_ = protocol::encode(feedback);
    queue(last_feedback_line_, now_s);
}

void SimulatedDevice::reply_error(std::uint32_t acknowledged, const std::string& code,
                                  const std::string& text, double now_s) {
    log_.push_back("error " + code + " for frame " + std::to_string(acknowledged) + ": " + text);
    queue(protocol::encode(protocol::ErrorFrame{acknowledged, code, text}), now_s);
}

void SimulatedDevice::queue(std::string line, double now_s) {
    if (silent_ || disconnected_) {
        return;
    }
    if (pending_output_bytes_ + line.size() > kMaxPendingOutputBytes) {
        ++replies_dropped_;
        return;
    }
    const bool garbled =
        garble_ || (lies_.garble_every_line > 0 && ++lies_.lines_sent % lies_.garble_every_line == 0);
    if (garbled && line.size() > 8) {
        // One flipped bit in the payload: the checksum no longer matches.
        line[line.size() / 2] = static_cast<char>(line[line.size() / 2] ^ 0x01);
    }
    pending_output_bytes_ += line.size();
    replies_.push_back({now_s + reply_delay_s_, std::move(line)});
}

}  // namespace talus::device
