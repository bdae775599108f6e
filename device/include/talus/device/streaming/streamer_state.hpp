#pragma once
#include <string>

namespace talus::device {

enum class StreamerState {
    kIdle,        // not started
    kConnecting,  // opening the link, asking for capabilities, clearing an old fault
    kHoming,      // the device's homing move
    kLeadIn,      // gliding from where homing left the platform to the plan's first pose
    kPlaying,
    kPausing,   // slowing to a hold
    kPaused,    // holding
    kResuming,  // speeding back up
    kStopping,  // slowing to a hold, then gliding to neutral
    kJogging,   // a jog: holding, or moving one axis while a control is held
    kFinished,  // see the outcome
};

/// "idle", "connecting", ..., "finished" (stable names used in events and JSON).
std::string streamer_state_name(StreamerState state);

}  // namespace talus::device
