#include "talus/device/streamer_state.hpp"

namespace talus::device {

std::string streamer_state_name(StreamerState state) {
    switch (state) {
        case StreamerState::kIdle:
            return "idle";
        case StreamerState::kConnecting:
            return "connecting";
        case StreamerState::kHoming:
            return "homing";
        case StreamerState::kLeadIn:
            return "lead_in";
        case StreamerState::kPlaying:
            return "playing";
        case StreamerState::kPausing:
            return "pausing";
        case StreamerState::kPaused:
            return "paused";
        case StreamerState::kResuming:
            return "resuming";
        case StreamerState::kStopping:
            return "stopping";
        case StreamerState::kFinished:
            return "finished";
    }
    return "unknown";
}

}  // namespace talus::device
