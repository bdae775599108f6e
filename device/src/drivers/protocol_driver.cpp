#include "talus/device/drivers/protocol_driver.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "talus/device/protocol/frame_codec.hpp"
#include "talus/device/protocol/micrometres.hpp"

namespace talus::device {

namespace {

/// A queue shorter than this cannot interpolate (it needs a segment) and leaves nothing to bridge a stall.
constexpr std::int64_t kMinQueueDepth = 2;
/// Beyond these a device's claim is not believed: no controller holds a million setpoints or interpolates
/// at a megahertz, and a host that trusted such a number would size its checks by it.
constexpr std::int64_t kMaxQueueDepth = 100'000;
constexpr std::int64_t kMaxControlRate_hz = 100'000;

/// Why a version 2 device's queue cannot be used as it describes it, if it cannot.
std::optional<std::string> implausible_queue(const protocol::CapabilitiesFrame& frame) {
    if (frame.queue_depth < kMinQueueDepth || frame.queue_depth > kMaxQueueDepth) {
        return "announces a queue of " + std::to_string(frame.queue_depth) +
               " timed setpoints (a believable one holds " + std::to_string(kMinQueueDepth) + " to " +
               std::to_string(kMaxQueueDepth) + ")";
    }
    if (frame.control_rate_hz < 1 || frame.control_rate_hz > kMaxControlRate_hz) {
        return "announces a control rate of " + std::to_string(frame.control_rate_hz) +
               " Hz (a believable one is 1 to " + std::to_string(kMaxControlRate_hz) + " Hz)";
    }
    return std::nullopt;
}

Capabilities capabilities_from(const protocol::CapabilitiesFrame& frame, int max_version) {
    Capabilities capabilities;
    capabilities.firmware = frame.firmware;
    capabilities.max_rate_hz = static_cast<double>(frame.max_rate_hz);
    capabilities.stroke_min_m = from_micrometres(frame.stroke_min_um);
    capabilities.stroke_max_m = from_micrometres(frame.stroke_max_um);
    capabilities.max_speed_m_s = from_micrometres(frame.max_speed_um_s);
    capabilities.home_lengths_m = lengths_from_micrometres(frame.home_um);
    capabilities.protocol_version = std::min(frame.version, max_version);
    if (capabilities.has_timed_queue()) {
        capabilities.queue_depth = frame.queue_depth;
        capabilities.control_rate_hz = static_cast<double>(frame.control_rate_hz);
    }
    return capabilities;
}

}  // namespace

ProtocolDriver::ProtocolDriver(std::unique_ptr<Link> link, kinematics::Mechanism mechanism,
                               ProtocolDriverOptions options)
    : Driver(std::move(mechanism)),
      link_(std::move(link)),
      options_(options),
      framer_(protocol::kMaxFrameBytes) {}

ProtocolDriver::~ProtocolDriver() {
    if (link_->is_open()) {
        link_->close();
    }
}

void ProtocolDriver::send(const std::string& line) {
    link_->write(line);
    ++frames_sent_;
    allowance_.host_frame_sent();
}

std::string ProtocolDriver::flood_message() const {
    return "the device sent " + std::to_string(allowance_.excess()) + " lines more than the " +
           std::to_string(frames_sent_) + " frames the host sent can explain (it may answer with " +
           std::to_string(InboundAllowance::kLinesPerHostFrame) + " lines per frame, " +
           std::to_string(InboundAllowance::kBurstLines) + " at once): a flood, the link cannot be trusted";
}

Capabilities ProtocolDriver::do_connect() {
    link_->open();
    framer_ = LineFramer(protocol::kMaxFrameBytes);
    allowance_.reset();
    frames_sent_ = 0;
    oversized_seen_ = 0;
    consecutive_bad_frames_ = 0;
    const std::uint32_t query = next_sequence();
    send(protocol::encode(protocol::QueryFrame{query}));
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(options_.connect_timeout_ms);
    std::string last_problem = "no answer";
    while (std::chrono::steady_clock::now() < deadline) {
        for (const std::string& line : framer_.feed(link_->read_waiting(10))) {
            if (!allowance_.take_line()) {
                if (allowance_.flooded()) {
                    link_->close();
                    throw DeviceError(link_->name() + ": " + flood_message());
                }
                continue;
            }
            const protocol::DecodeResult decoded = protocol::decode(line);
            if (!decoded.frame) {
                last_problem = decoded.message;
                continue;
            }
            const auto* answer = std::get_if<protocol::CapabilitiesFrame>(&*decoded.frame);
            if (answer && answer->acknowledged != query) {
                last_problem = "a capabilities frame answering frame " +
                               std::to_string(answer->acknowledged) + ", not the query " +
                               std::to_string(query);
                continue;
            }
            if (answer) {
                if (answer->version < protocol::kOldestVersion || answer->version > protocol::kVersion) {
                    link_->close();
                    throw DeviceError(link_->name() + " speaks protocol version " +
                                      std::to_string(answer->version) + ", this program versions " +
                                      std::to_string(protocol::kOldestVersion) + " to " +
                                      std::to_string(protocol::kVersion));
                }
                if (answer->version >= protocol::kTimedQueueVersion) {
                    if (const std::optional<std::string> problem = implausible_queue(*answer)) {
                        link_->close();
                        throw DeviceError(link_->name() + " " + *problem + ": refused");
                    }
                }
                return capabilities_from(*answer, options_.max_protocol_version);
            }
        }
    }
    link_->close();
    throw DeviceError(link_->name() + " did not answer the capabilities query within " +
                      std::to_string(options_.connect_timeout_ms) + " ms (" + last_problem +
                      "): is the device on and is this its port?");
}

void ProtocolDriver::do_disconnect() {
    link_->close();
}

std::uint32_t ProtocolDriver::do_home() {
    const std::uint32_t sequence = next_sequence();
    send(protocol::encode(protocol::HomeFrame{sequence}));
    return sequence;
}

std::uint32_t ProtocolDriver::do_send_setpoint(const Setpoint& setpoint) {
    const std::uint32_t sequence = next_sequence();
    send(protocol::encode(protocol::SetpointFrame{sequence, to_microseconds(setpoint.time_s),
                                                  lengths_to_micrometres(setpoint.lengths_m)}));
    return sequence;
}

std::uint32_t ProtocolDriver::do_send_timed_setpoint(const Setpoint& setpoint, bool last) {
    const std::uint32_t sequence = next_sequence();
    send(protocol::encode(protocol::TimedSetpointFrame{sequence, to_microseconds(setpoint.time_s),
                                                       lengths_to_micrometres(setpoint.lengths_m), last}));
    return sequence;
}

std::uint32_t ProtocolDriver::do_cut_queue(double after_device_s) {
    const std::uint32_t sequence = next_sequence();
    send(protocol::encode(protocol::CutFrame{sequence, to_microseconds(after_device_s)}));
    return sequence;
}

std::uint32_t ProtocolDriver::do_heartbeat() {
    const std::uint32_t sequence = next_sequence();
    send(protocol::encode(protocol::HeartbeatFrame{sequence}));
    return sequence;
}

std::uint32_t ProtocolDriver::do_emergency_stop() {
    const std::uint32_t sequence = next_sequence();
    send(protocol::encode(protocol::EmergencyStopFrame{sequence}));
    return sequence;
}

std::uint32_t ProtocolDriver::do_reset_faults() {
    const std::uint32_t sequence = next_sequence();
    send(protocol::encode(protocol::ResetFrame{sequence}));
    return sequence;
}

std::uint32_t ProtocolDriver::do_hold_in_place() {
    const std::uint32_t sequence = next_sequence();
    send(protocol::encode(protocol::HoldFrame{sequence}));
    return sequence;
}

FeedbackBatch ProtocolDriver::do_poll_feedback() {
    FeedbackBatch batch;
    std::string bytes;
    try {
        bytes = link_->read_available();
    } catch (const DeviceError& error) {
        batch.failure = error.what();
        return batch;
    }
    if (bytes.size() > Link::kMaxReadBytes) {
        bytes.resize(Link::kMaxReadBytes);  // a link that breaks its bound: the rest is lost, never buffered
    }
    for (const std::string& line : framer_.feed(bytes)) {
        if (!allowance_.take_line()) {
            ++batch.excess_lines;  // beyond what the host's frames explain: not even decoded
            continue;
        }
        if (!take_line(line, batch)) {
            return batch;
        }
    }
    if (framer_.oversized_lines() != oversized_seen_) {
        oversized_seen_ = framer_.oversized_lines();
        count_bad_frame("a line longer than any frame", batch);
    }
    if (allowance_.flooded() && !batch.failure) {
        batch.failure = flood_message();
    }
    return batch;
}

bool ProtocolDriver::take_line(const std::string& line, FeedbackBatch& batch) {
    const protocol::DecodeResult decoded = protocol::decode(line);
    if (!decoded.frame) {
        count_bad_frame(decoded.message, batch);
        return !batch.failure;
    }
    consecutive_bad_frames_ = 0;
    if (const auto* feedback = std::get_if<protocol::FeedbackFrame>(&*decoded.frame)) {
        const std::optional<DeviceState> state = device_state_from_letter(feedback->state);
        if (!state) {
            batch.failure = "the device reported an unknown state '" + std::string(1, feedback->state) + "'";
            return false;
        }
        batch.feedback.push_back(Feedback{feedback->acknowledged,
                                          from_microseconds(feedback->time_us),
                                          lengths_from_micrometres(feedback->measured_um),
                                          *state,
                                          feedback->faults,
                                          {}});
        return true;
    }
    if (const auto* error = std::get_if<protocol::ErrorFrame>(&*decoded.frame)) {
        batch.failure = "the device refused frame " + std::to_string(error->acknowledged) + " (" +
                        error->code + "): " + error->text;
        return false;
    }
    // A late capabilities answer or a host frame echoed back: harmless, and nothing to log.
    return true;
}

void ProtocolDriver::count_bad_frame(const std::string& why, FeedbackBatch& batch) {
    ++consecutive_bad_frames_;
    ++batch.corrupted_lines;
    const std::string message = "corrupted frame from the device: " + why;
    if (consecutive_bad_frames_ >= options_.max_consecutive_bad_frames) {
        batch.failure =
            std::to_string(consecutive_bad_frames_) +
            " corrupted frames in a row from the device, the link cannot be trusted (last: " + why + ")";
    } else {
        batch.warnings.push_back(message);
    }
}

}  // namespace talus::device
