#include "support/loopback_host.hpp"

#include "support/profiles.hpp"
#include "talus/device/drivers/device_choice.hpp"

namespace talus::testing {

LoopbackHost::LoopbackHost(double time_scale)
    : LoopbackHost(time_scale, [](device::SimulatedDeviceConfig&) {}) {}

LoopbackHost::LoopbackHost(double time_scale,
                           const std::function<void(device::SimulatedDeviceConfig&)>& adjust)
    : mechanism(default_mechanism()) {
    device::SimulatedDeviceConfig config = device::simulated_device_for(mechanism, time_scale);
    adjust(config);
    auto loopback = std::make_unique<device::LoopbackLink>(config, time_scale);
    link = loopback.get();
    driver = std::make_unique<device::ProtocolDriver>(std::move(loopback), mechanism);
}

}  // namespace talus::testing
