#include "talus/device/drivers/driver.hpp"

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
    pending_.clear();  // a new session: nothing sent in it yet
    connected_ = true;
    return capabilities_;
}

void Driver::disconnect() {
    if (connected_) {
        connected_ = false;
        pending_.clear();
        do_disconnect();
    }
}

void Driver::require_connected(const char* what) const {
    if (!connected_) {
        throw DeviceError(std::string("cannot ") + what + ": the device is not connected");
    }
}

void Driver::sent(std::uint32_t sequence, FrameKind kind) {
    pending_.sent(SentFrame{sequence, kind, std::chrono::steady_clock::now()});
}

std::uint32_t Driver::home() {
    require_connected("home");
    limiter_.forget_previous_setpoint();
    queue_.forget();
    const std::uint32_t sequence = do_home();
    sent(sequence, FrameKind::kHome);
    return sequence;
}

void Driver::refuse(const std::string& violation) {
    emergency_stop();
    throw LimitViolation("safety limiter halted the device: " + violation);
}

Setpoint Driver::send_setpoint(double time_s, const kinematics::LegLengths& lengths_m,
                               std::int64_t reference) {
    require_connected("send a setpoint");
    Setpoint setpoint{0, time_s, lengths_m};
    if (std::optional<std::string> violation = limiter_.check(setpoint)) {
        refuse(*violation);
    }
    setpoint.sequence = do_send_setpoint(setpoint);
    pending_.sent(SentFrame{setpoint.sequence, FrameKind::kSetpoint, std::chrono::steady_clock::now(), time_s,
                            lengths_m, reference});
    return setpoint;
}

std::optional<std::string> Driver::preview_setpoint(double time_s,
                                                    const kinematics::LegLengths& lengths_m) const {
    return limiter_.preview(Setpoint{0, time_s, lengths_m});
}

Setpoint Driver::send_timed_setpoint(double device_time_s, const kinematics::LegLengths& lengths_m, bool last,
                                     double device_now_s, std::int64_t reference) {
    require_connected("queue a timed setpoint");
    if (!capabilities_.has_timed_queue()) {
        throw DeviceError(name() + " speaks protocol version " +
                          std::to_string(capabilities_.protocol_version) + ", which has no timed setpoints");
    }
    Setpoint setpoint{0, device_time_s, lengths_m};
    // The queue first: the limiter remembers what it passes as the next one's predecessor.
    if (std::optional<std::string> violation = queue_.check(setpoint, device_now_s)) {
        refuse(*violation);
    }
    if (std::optional<std::string> violation = limiter_.check(setpoint)) {
        refuse(*violation);
    }
    setpoint.sequence = do_send_timed_setpoint(setpoint, last);
    queue_.queued(setpoint);
    pending_.sent(SentFrame{setpoint.sequence, FrameKind::kTimedSetpoint, std::chrono::steady_clock::now(),
                            device_time_s, lengths_m, reference});
    return setpoint;
}

std::uint32_t Driver::cut_queue(double after_device_s) {
    require_connected("cut the queue");
    if (const std::optional<Setpoint> kept = queue_.cut_after(after_device_s)) {
        limiter_.continue_from(*kept);
    } else {
        limiter_.forget_previous_setpoint();  // nothing queued is left: motion starts where the legs are
    }
    const std::uint32_t sequence = do_cut_queue(after_device_s);
    sent(sequence, FrameKind::kCut);
    return sequence;
}

std::uint32_t Driver::heartbeat() {
    require_connected("send a heartbeat");
    const std::uint32_t sequence = do_heartbeat();
    sent(sequence, FrameKind::kHeartbeat);
    return sequence;
}

std::optional<std::uint32_t> Driver::emergency_stop() noexcept {
    limiter_.forget_previous_setpoint();
    queue_.forget();  // the device flushes its queue
    if (!connected_) {
        return std::nullopt;
    }
    try {
        const std::uint32_t sequence = do_emergency_stop();
        sent(sequence, FrameKind::kEmergencyStop);
        return sequence;
    } catch (...) {
        // The link is gone; the device's own host timeout halts it. Nothing more can be done from here.
        return std::nullopt;
    }
}

std::uint32_t Driver::reset_faults() {
    require_connected("reset faults");
    limiter_.forget_previous_setpoint();
    queue_.forget();
    const std::uint32_t sequence = do_reset_faults();
    sent(sequence, FrameKind::kReset);
    return sequence;
}

std::uint32_t Driver::hold_in_place() {
    require_connected("tell the device to hold");
    if (!capabilities_.can_hold_in_place()) {
        throw DeviceError(name() + " speaks protocol version " +
                          std::to_string(capabilities_.protocol_version) +
                          ", which cannot hold in place: an emergency stop is cleared only by a reset "
                          "and a homing move");
    }
    limiter_.forget_previous_setpoint();  // the next setpoint starts from the measured lengths
    queue_.forget();
    const std::uint32_t sequence = do_hold_in_place();
    sent(sequence, FrameKind::kHold);
    return sequence;
}

FeedbackBatch Driver::poll_feedback() {
    if (!connected_) {
        FeedbackBatch batch;
        batch.failure = "the device is not connected";
        return batch;
    }
    FeedbackBatch raw = do_poll_feedback();
    FeedbackBatch batch;
    sort_answers(raw, batch);
    if (!batch.feedback.empty()) {
        limiter_.note_measured(batch.feedback.back().measured_m);
    }
    return batch;
}

void Driver::sort_answers(FeedbackBatch& raw, FeedbackBatch& batch) {
    batch.warnings = std::move(raw.warnings);
    batch.corrupted_lines = raw.corrupted_lines;
    batch.excess_lines = raw.excess_lines;
    pending_.corrupted_lines(static_cast<std::size_t>(raw.corrupted_lines));
    const std::int64_t stale_before = pending_.stale();
    const std::int64_t excused_before = pending_.excused();
    for (Feedback& feedback : raw.feedback) {
        PendingAnswers::Taken taken = pending_.take(feedback.acknowledged_sequence);
        if (taken.verdict == PendingAnswers::Verdict::kAnswer) {
            feedback.answered = taken.frame;
            batch.feedback.push_back(feedback);
        } else if (taken.verdict == PendingAnswers::Verdict::kStale) {
            if (!batch.stale_alarm && (feedback.fault_bits != 0 || is_halted(feedback.state))) {
                batch.stale_alarm = feedback;
            }
        } else {
            batch.failure = taken.problem;  // what came after a protocol fault is not looked at
            break;
        }
    }
    batch.stale = pending_.stale() - stale_before;
    batch.excused = pending_.excused() - excused_before;
    if (!batch.failure) {
        batch.failure = std::move(raw.failure);
    }
    if (!batch.failure && pending_.overflowed() > 0) {
        batch.failure = std::to_string(PendingAnswers::kMaxPending) +
                        " frames in a row went without an answer from the device";
    }
}

}  // namespace talus::device
