#pragma once
// The host side of a run on the in-process simulator, as the device suites build it: the shipped
// mechanism, and a ProtocolDriver over a LoopbackLink to a SimulatedDevice running time_scale times faster
// than real time (the whole protocol, no tty).
#include <functional>
#include <memory>

#include "talus/device/drivers/loopback_link.hpp"
#include "talus/device/drivers/protocol_driver.hpp"
#include "talus/kinematics/mechanism.hpp"

namespace talus::testing {

struct LoopbackHost {
    explicit LoopbackHost(double time_scale);
    /// With the simulated device as `adjust` leaves the profile's (its protocol version, drives, record).
    LoopbackHost(double time_scale, const std::function<void(device::SimulatedDeviceConfig&)>& adjust);

    kinematics::Mechanism mechanism;
    device::LoopbackLink* link = nullptr;  // owned by the driver
    std::unique_ptr<device::ProtocolDriver> driver;
};

}  // namespace talus::testing
