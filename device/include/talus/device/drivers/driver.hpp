#pragma once
// The one interface every device driver implements. Not thread-safe: a driver is used from one thread at a
// time, the streamer's while a run plays (a QSerialPort must live on the thread that uses it, so drivers
// open their link in connect() and close it in disconnect(), on the caller's thread).
//
// Every setpoint goes through the safety limiter before the subclass sees it; a refused setpoint halts the
// device (emergency stop) and throws LimitViolation. Subclasses cannot bypass it: send_setpoint is not
// virtual.
//
// The driver remembers every frame it sent until the device answers it (PendingAnswers), and
// poll_feedback returns only feedback that answers one of them: a duplicate or stale acknowledgement is
// counted and dropped, and one for a frame never sent, or an answer that leaves older frames unanswered, is
// a failure naming the sequence numbers. What is still unanswered, and since when, is asked here.
#include <cstdint>
#include <optional>
#include <string>

#include "talus/device/drivers/capabilities.hpp"
#include "talus/device/drivers/device_error.hpp"
#include "talus/device/drivers/feedback_batch.hpp"
#include "talus/device/drivers/setpoint.hpp"
#include "talus/device/safety/pending_answers.hpp"
#include "talus/device/safety/queue_invariants.hpp"
#include "talus/device/safety/safety_limiter.hpp"
#include "talus/kinematics/mechanism.hpp"

namespace talus::device {

class Driver {
  public:
    /// The mechanism is the device profile's: its stroke and speed narrow the device's own, and every
    /// setpoint's pose is checked against its joint limits.
    explicit Driver(kinematics::Mechanism mechanism) : mechanism_(std::move(mechanism)) {}
    virtual ~Driver() = default;
    Driver(const Driver&) = delete;
    Driver& operator=(const Driver&) = delete;

    /// Opens the link and asks the device what it can do. Throws DeviceError.
    Capabilities connect();
    void disconnect();
    bool is_connected() const { return connected_; }
    const Capabilities& capabilities() const { return capabilities_; }
    const SafetyLimits& limits() const { return limiter_.limits(); }
    const kinematics::Mechanism& mechanism() const { return mechanism_; }

    /// Starts the device's homing move; feedback to later frames says when it is done (state ready).
    /// Returns the frame's sequence number.
    std::uint32_t home();
    /// Checks, then sends; returns the setpoint as sent (with its sequence number). reference: what the
    /// caller calls it, handed back with its answer (Feedback::answered).
    Setpoint send_setpoint(double time_s, const kinematics::LegLengths& lengths_m,
                           std::int64_t reference = -1);
    /// What send_setpoint's check would say about this setpoint now, sending nothing (nullopt: it would
    /// pass).
    std::optional<std::string> preview_setpoint(double time_s, const kinematics::LegLengths& lengths_m) const;
    /// Protocol version 2: checks the setpoint as send_setpoint does, and the queue's invariants with the
    /// caller's estimate of the device's clock now (device_now_s), then queues it on the device for
    /// device_time_s. last: the end of a motion (the device holds there once it has executed it).
    Setpoint send_timed_setpoint(double device_time_s, const kinematics::LegLengths& lengths_m, bool last,
                                 double device_now_s, std::int64_t reference = -1);
    /// Protocol version 2: the device discards every setpoint queued for after after_device_s, and the
    /// next one queued continues from the last one kept. Returns the frame's sequence number.
    std::uint32_t cut_queue(double after_device_s);
    /// How timed setpoints are checked (the streamer sets it once it knows its lead).
    void set_queue_limits(const QueueLimits& limits) { queue_ = QueueInvariants(limits); }
    /// Asks for feedback without commanding anything; returns the frame's sequence number.
    std::uint32_t heartbeat();
    /// Halts the device at once. Never throws: it is what is called when everything else went wrong.
    /// Returns the stop frame's sequence number, whose answer confirms the halt (HaltConfirmation), or
    /// nothing when it could not be sent (not connected, the link gone).
    std::optional<std::uint32_t> emergency_stop() noexcept;
    /// Clears the device's latched faults and emergency stop; it then needs a new home before it moves.
    /// Returns the frame's sequence number.
    std::uint32_t reset_faults();
    /// Protocol version 3: the device ends a motion of setpoints, or releases an emergency stop with no
    /// latched fault, and holds where the legs are (ready, still homed; it takes setpoints from there, and
    /// does not time out when the host goes). Throws DeviceError (nothing sent) for a device that cannot
    /// (Capabilities::can_hold_in_place). Returns the frame's sequence number; the device refuses it (an
    /// error frame) with a fault latched.
    std::uint32_t hold_in_place();
    /// What arrived since the last poll, without waiting: only answers to frames sent and not yet answered.
    FeedbackBatch poll_feedback();
    /// The oldest frame sent that has no answer yet (nullptr when every frame has its answer). Valid until
    /// the next call that sends or polls.
    const SentFrame* oldest_unanswered() const { return pending_.oldest(); }
    bool setpoint_unanswered() const { return pending_.setpoint_pending(); }
    std::size_t unanswered() const { return pending_.size(); }
    /// The sequence number of the last frame sent since connect, if any.
    std::optional<std::uint32_t> last_sequence_sent() const { return pending_.last_sent(); }
    /// "sim", "serial:/dev/ttyUSB0".
    virtual std::string name() const = 0;

  protected:
    virtual Capabilities do_connect() = 0;
    virtual void do_disconnect() = 0;
    virtual std::uint32_t do_home() = 0;
    virtual std::uint32_t do_send_setpoint(const Setpoint& setpoint) = 0;
    virtual std::uint32_t do_send_timed_setpoint(const Setpoint& setpoint, bool last) = 0;
    virtual std::uint32_t do_cut_queue(double after_device_s) = 0;
    virtual std::uint32_t do_heartbeat() = 0;
    virtual std::uint32_t do_emergency_stop() = 0;
    virtual std::uint32_t do_reset_faults() = 0;
    virtual std::uint32_t do_hold_in_place() = 0;
    virtual FeedbackBatch do_poll_feedback() = 0;

  private:
    void require_connected(const char* what) const;
    void sent(std::uint32_t sequence, FrameKind kind);
    /// A refused setpoint halts the device; the caller learns why.
    [[noreturn]] void refuse(const std::string& violation);
    /// Sorts what the device sent into answers (kept), stale frames (counted) and protocol faults.
    void sort_answers(FeedbackBatch& raw, FeedbackBatch& batch);

    kinematics::Mechanism mechanism_;
    Capabilities capabilities_;
    SafetyLimiter limiter_;
    QueueInvariants queue_;
    PendingAnswers pending_;
    bool connected_ = false;
};

}  // namespace talus::device
