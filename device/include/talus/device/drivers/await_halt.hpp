#pragma once
// Waits, for at most `bound`, for the device to confirm a halt just sent (HaltConfirmation), reading its
// answers; for a caller with no loop of its own to read them in (a homing move stopped from the console).
// What else the device sent meanwhile is read and dropped: the halt is what matters now.
#include <chrono>
#include <cstdint>
#include <optional>

#include "talus/device/drivers/driver.hpp"
#include "talus/device/safety/halt_confirmation.hpp"

namespace talus::device {

/// stop_sequence: what Driver::emergency_stop() returned. nullopt: the device confirmed the halt.
std::optional<HaltUnconfirmed> await_halt(Driver& driver, std::optional<std::uint32_t> stop_sequence,
                                          std::chrono::milliseconds bound);

}  // namespace talus::device
