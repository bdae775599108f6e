#include "talus/device/drivers/loopback_link.hpp"

#include <thread>

#include "talus/device/drivers/device_error.hpp"

namespace talus::device {

LoopbackLink::LoopbackLink(SimulatedDeviceConfig config, double time_scale)
    : clock_(time_scale), device_rate_(1.0 + config.clock_rate_ppm * 1e-6), device_(std::move(config), 0.0) {}

void LoopbackLink::open() {
    if (device_.disconnected()) {
        throw DeviceError("the simulated device is gone (disconnected)");
    }
    open_ = true;
}

void LoopbackLink::close() {
    open_ = false;
}

void LoopbackLink::require_open() const {
    if (!open_) {
        throw DeviceError("the link to the simulated device is closed");
    }
    if (device_.disconnected()) {
        throw DeviceError("the simulated device disconnected");
    }
}

void LoopbackLink::write(std::string_view bytes) {
    require_open();
    device_.receive(bytes, device_now_s());
}

std::string LoopbackLink::read_available() {
    require_open();
    const double now_s = device_now_s();
    device_.advance(now_s);
    return device_.take_output(now_s, kMaxReadBytes);
}

std::string LoopbackLink::read_waiting(int timeout_ms) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    std::string bytes = read_available();
    while (bytes.empty() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        bytes = read_available();
    }
    return bytes;
}

}  // namespace talus::device
