#pragma once
// Whether the device confirmed a halt the host asked for. An emergency stop sent is not a platform
// stopped: a firmware that answers the stop still moving, or never answers it, leaves legs that may move.
// The host waits, for at most the watchdog bound from the stop frame, for the answer to that frame, and
// believes the halt only when the answer says the device is halted (emergency stopped or faulted). Anything
// else (no answer in time, an answer saying it moves or holds, a link that failed first) is unconfirmed:
// the clinician is told to use the hardware stop.
//
// Pure rules on time points handed in; no clock and no I/O of its own.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "talus/device/drivers/feedback.hpp"

namespace talus::device {

/// Why a halt is not confirmed, as data (the args of the halt_unconfirmed fault, run_event_code.hpp).
struct HaltUnconfirmed {
    enum class Why {
        kNoAnswer,   // no answer to the stop frame within the bound
        kNotHalted,  // the answer to the stop frame says the device is not halted
        kNotSent,    // the stop frame could not be sent (no link)
        kLinkLost,   // the link failed before the answer came
    };
    Why why = Why::kNoAnswer;
    /// kNotHalted: the state the device claimed.
    std::optional<DeviceState> state;
    double waited_ms = 0.0;
    double bound_ms = 0.0;
    /// kLinkLost: what the link said.
    std::string link_failure;
};

/// "no_answer", "not_halted", "not_sent", "link_lost": the why arg of a halt_unconfirmed fault.
std::string halt_unconfirmed_why_name(HaltUnconfirmed::Why why);
/// The engineer's English for it ("the device did not confirm the emergency stop (...): use the hardware
/// stop"), for the run's events and reason.
std::string describe(const HaltUnconfirmed& unconfirmed);

class HaltConfirmation {
  public:
    using Clock = std::chrono::steady_clock;

    /// A stop frame sent (its sequence) at sent_at, or none (nullopt: it could not be sent).
    HaltConfirmation(std::optional<std::uint32_t> stop_sequence, Clock::time_point sent_at,
                     Clock::duration bound);

    /// Every answer read after the stop was sent; only the stop frame's own answer decides.
    void answer(const Feedback& feedback);
    /// The link failed (what it said); a halt not yet confirmed stays unconfirmed.
    void link_failed(const std::string& failure);

    bool confirmed() const { return confirmed_; }
    /// Still waiting for the answer at `now` (neither decided nor past the bound).
    bool waiting(Clock::time_point now) const;
    /// Why the halt is not confirmed at `now`; nullopt once confirmed, or while still waiting.
    std::optional<HaltUnconfirmed> unconfirmed(Clock::time_point now) const;
    Clock::time_point deadline() const { return sent_at_ + bound_; }

  private:
    double milliseconds_since_sent(Clock::time_point now) const;

    std::optional<std::uint32_t> stop_sequence_;
    Clock::time_point sent_at_;
    Clock::duration bound_;
    bool confirmed_ = false;
    std::optional<HaltUnconfirmed> refuted_;  // decided against, before the bound
};

}  // namespace talus::device
