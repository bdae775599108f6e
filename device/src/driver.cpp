#include "talus/device/driver.hpp"

namespace talus::device {

Capabilities Driver::connect() {
    if (connected_) {
        return capabilities_;
    }
    capabilities_ = do_connect();
    try {
        limiter_ = SafetyLimiter(strictest_limits(capabilities_, mechanism_), mechanism_);
    } catch (...) {
        do_disconnect();
        throw;
    }
    connected_ = true;
    return capabilities_;
}

void Driver::disconnect() {
    if (connected_) {
        connected_ = false;
        do_disconnect();
    }
}

void Driver::require_connected(const char* what) const {
    if (!connected_) {
        throw DeviceError(std::string("cannot ") + what + ": the device is not connected");
    }
}

std::uint32_t Driver::home() {
    require_connected("home");
    limiter_.forget_previous_setpoint();
    return do_home();
}

Setpoint Driver::send_setpoint(double time_s, const kinematics::LegLengths& lengths_m) {
    require_connected("send a setpoint");
    Setpoint setpoint{0, time_s, lengths_m};
    if (std::optional<std::string> violation = limiter_.check(setpoint)) {
        emergency_stop();
        throw LimitViolation("safety limiter halted the device: " + *violation);
    }
    setpoint.sequence = do_send_setpoint(setpoint);
    return setpoint;
}

std::uint32_t Driver::heartbeat() {
    require_connected("send a heartbeat");
    return do_heartbeat();
}

void Driver::emergency_stop() noexcept {
    limiter_.forget_previous_setpoint();
    if (!connected_) {
        return;
    }
    try {
        do_emergency_stop();
    } catch (...) {
        // The link is gone; the device's own host timeout halts it. Nothing more can be done from here.
    }
}

std::uint32_t Driver::reset_faults() {
    require_connected("reset faults");
    limiter_.forget_previous_setpoint();
    return do_reset_faults();
}

FeedbackBatch Driver::poll_feedback() {
    if (!connected_) {
        return {{}, {}, "the device is not connected"};
    }
    FeedbackBatch batch = do_poll_feedback();
    if (!batch.feedback.empty()) {
        limiter_.note_measured(batch.feedback.back().measured_m);
    }
    return batch;
}

}  // namespace talus::device
