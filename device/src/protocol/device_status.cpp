#include "talus/device/protocol/device_status.hpp"

#include <array>
#include <utility>

#include "talus/kinematics/enum_names.hpp"

namespace talus::device {

namespace {

/// The state letters of the wire protocol are the enum's values; the names are the log's and the CLI's.
constexpr EnumNames<DeviceState, 6> kStateNames{{{
    {DeviceState::kIdle, "idle"},
    {DeviceState::kHoming, "homing"},
    {DeviceState::kReady, "ready"},
    {DeviceState::kMoving, "moving"},
    {DeviceState::kEmergencyStopped, "emergency_stopped"},
    {DeviceState::kFaulted, "faulted"},
}}};

}  // namespace

std::optional<DeviceState> device_state_from_letter(char letter) {
    for (const auto& [state, name] : kStateNames.entries) {
        if (static_cast<char>(state) == letter) {
            return state;
        }
    }
    return std::nullopt;
}

std::string state_name(DeviceState state) {
    return std::string(kStateNames.name(state));
}

std::string describe_fault_bits(std::uint32_t bits) {
    static constexpr std::array<std::pair<std::uint32_t, const char*>, 9> kNames{{
        {fault_bit::kHostTimeout, "host_timeout"},
        {fault_bit::kStrokeLimit, "stroke_limit"},
        {fault_bit::kSpeedLimit, "speed_limit"},
        {fault_bit::kActuatorStall, "actuator_stall"},
        {fault_bit::kBadFrames, "bad_frames"},
        {fault_bit::kHardwareStop, "hardware_stop"},
        {fault_bit::kQueueUnderrun, "queue_underrun"},
        {fault_bit::kQueueRejected, "queue_rejected"},
        {fault_bit::kInternal, "internal"},
    }};
    std::string text;
    std::uint32_t unnamed = bits;
    for (const auto& [bit, name] : kNames) {
        if (bits & bit) {
            text += text.empty() ? "" : ", ";
            text += name;
            unnamed &= ~bit;
        }
    }
    if (unnamed != 0) {
        text += text.empty() ? "" : ", ";
        text += "unknown bits 0x" + [unnamed] {
            static constexpr char kHex[] = "0123456789ABCDEF";
            std::string hex;
            for (std::uint32_t rest = unnamed; rest != 0; rest >>= 4) {
                hex.insert(hex.begin(), kHex[rest & 0xF]);
            }
            return hex;
        }();
    }
    return text.empty() ? "none" : text;
}

}  // namespace talus::device
