#include "talus/device/streaming/streamer_state.hpp"

#include "talus/kinematics/enum_names.hpp"

namespace talus::device {
namespace {

constexpr EnumNames<StreamerState, 11> kStateNames{{{
    {StreamerState::kIdle, "idle"},
    {StreamerState::kConnecting, "connecting"},
    {StreamerState::kHoming, "homing"},
    {StreamerState::kLeadIn, "lead_in"},
    {StreamerState::kPlaying, "playing"},
    {StreamerState::kPausing, "pausing"},
    {StreamerState::kPaused, "paused"},
    {StreamerState::kResuming, "resuming"},
    {StreamerState::kStopping, "stopping"},
    {StreamerState::kJogging, "jogging"},
    {StreamerState::kFinished, "finished"},
}}};

}  // namespace

std::string streamer_state_name(StreamerState state) {
    return std::string(kStateNames.name(state));
}

}  // namespace talus::device
