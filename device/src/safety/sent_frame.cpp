#include "talus/device/safety/sent_frame.hpp"

namespace talus::device {

std::string frame_kind_name(FrameKind kind) {
    switch (kind) {
        case FrameKind::kHome:
            return "home";
        case FrameKind::kSetpoint:
            return "setpoint";
        case FrameKind::kHeartbeat:
            return "heartbeat";
        case FrameKind::kEmergencyStop:
            return "emergency stop";
        case FrameKind::kReset:
            return "reset";
        case FrameKind::kTimedSetpoint:
            return "timed setpoint";
        case FrameKind::kCut:
            return "queue cut";
        case FrameKind::kHold:
            return "hold";
    }
    return "frame";
}

std::string describe_frame(const SentFrame& frame) {
    const std::string wire = "frame " + std::to_string(frame.sequence);
    if (is_setpoint(frame.kind) && frame.reference >= 0) {
        return std::string(frame.kind == FrameKind::kTimedSetpoint ? "timed setpoint " : "setpoint ") +
               std::to_string(frame.reference) + " (" + wire + ")";
    }
    return "the " + frame_kind_name(frame.kind) + " (" + wire + ")";
}

}  // namespace talus::device
