#pragma once
// A Link to a SimulatedDevice in the same process: the full protocol, framing and checksums included, with
// no tty. The device runs on session time (time-scaled when asked), advanced whenever the link is used.
#include <memory>

#include "talus/device/drivers/link.hpp"
#include "talus/device/sim/simulated_device.hpp"
#include "talus/device/streaming/session_clock.hpp"

namespace talus::device {

class LoopbackLink : public Link {
  public:
    LoopbackLink(SimulatedDeviceConfig config, double time_scale = 1.0);

    void open() override;
    void close() override;
    bool is_open() const override { return open_; }
    void write(std::string_view bytes) override;
    std::string read_available() override;
    std::string read_waiting(int timeout_ms) override;
    std::string name() const override { return "sim"; }

    /// For tests: inject or schedule faults on the device behind the link.
    SimulatedDevice& device() { return device_; }

  private:
    void require_open() const;
    /// The device's clock: session time at the device's rate (SimulatedDeviceConfig::clock_rate_ppm).
    double device_now_s() const { return clock_.now_s() * device_rate_; }

    SessionClock clock_;
    double device_rate_;
    SimulatedDevice device_;
    bool open_ = false;
};

}  // namespace talus::device
