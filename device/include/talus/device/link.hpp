#pragma once
// A byte pipe to the device: a serial port, or the simulated device in the same process.
// Used from one thread only (the streamer's); every call throws DeviceError when the link has failed.
#include <string>
#include <string_view>

namespace talus::device {

class Link {
  public:
    virtual ~Link() = default;
    virtual void open() = 0;
    virtual void close() = 0;
    virtual bool is_open() const = 0;
    virtual void write(std::string_view bytes) = 0;
    /// Whatever has arrived, without waiting.
    virtual std::string read_available() = 0;
    /// Waits up to timeout_ms for bytes (used while connecting); returns what arrived, maybe nothing.
    virtual std::string read_waiting(int timeout_ms) = 0;
    /// "serial:/dev/ttyUSB0", "sim".
    virtual std::string name() const = 0;
};

}  // namespace talus::device
