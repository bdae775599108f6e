#pragma once
// What a device says about itself in every feedback frame: one state and a set of latched fault bits.
// The wire letters and bit values are the protocol's (device/PROTOCOL.md); keep them in step.
#include <cstdint>
#include <optional>
#include <string>

namespace talus::device {

enum class DeviceState : char {
    kIdle = 'I',              // powered, not homed: refuses setpoints
    kHoming = 'H',            // running its homing move
    kReady = 'R',             // homed and holding still
    kMoving = 'M',            // following setpoints
    kEmergencyStopped = 'E',  // halted by an emergency stop; needs a reset and a new home
    kFaulted = 'F',           // halted by a latched fault; needs a reset and a new home
};

/// Fault bits, latched by the device until a reset frame.
namespace fault_bit {
constexpr std::uint32_t kHostTimeout = 0x01;     // no valid frame from the host within its bound
constexpr std::uint32_t kStrokeLimit = 0x02;     // a setpoint outside the device's own stroke
constexpr std::uint32_t kSpeedLimit = 0x04;      // a setpoint asking for more than the device's speed
constexpr std::uint32_t kActuatorStall = 0x08;   // the drive detected an actuator that does not move
constexpr std::uint32_t kBadFrames = 0x10;       // too many corrupted frames from the host
constexpr std::uint32_t kHardwareStop = 0x20;    // the hardware stop button
constexpr std::uint32_t kQueueUnderrun = 0x40;   // version 2: the timed queue ran dry mid-motion
constexpr std::uint32_t kQueueRejected = 0x100;  // version 2: a timed setpoint or cut the queue cannot take
constexpr std::uint32_t kInternal = 0x80000000;  // anything else the firmware cannot go on with
}  // namespace fault_bit

std::optional<DeviceState> device_state_from_letter(char letter);
/// "moving", "emergency_stopped", ... (stable names used in events and JSON).
std::string state_name(DeviceState state);
/// "host_timeout, speed_limit", or "none".
std::string describe_fault_bits(std::uint32_t bits);
/// The device halts in these states; nothing moves until a reset and a new home.
inline bool is_halted(DeviceState state) {
    return state == DeviceState::kEmergencyStopped || state == DeviceState::kFaulted;
}

}  // namespace talus::device
