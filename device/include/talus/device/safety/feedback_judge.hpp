#pragma once
// What the host refuses to believe in the device's feedback, whatever the device sends. Pure rules, no
// clock of its own and no I/O: the streamer hands it every answer and every stale frame, and ends the run
// with the reason it gives.
//
// - Lengths: a measurement must be finite and within the stroke (the device's and the profile's, whichever
//   is wider) widened by a margin; anything else is no measurement at all.
// - Latched faults, in any state: once the run has decided how to start (judge_faults_after), an answer to
//   a later frame with fault bits set, or in a halted state the host did not ask for, is a fault. Before
//   that, during connect and reset, latched faults are the old run's and the reset clears them.
// - A setpoint's answer must say the device is following setpoints (moving or ready).
// - The device's clock (TIME_US): within 0..2^53 us, never backwards from one answer to the next, and never
// further forward
//   than the host's own time allows. Answer i was stamped after its frame was sent and before the host read
//   it, so between answers i-1 and i the device's clock may advance at most (read_i - sent_{i-1}) *
//   time_scale, plus clock_slack_s.
// - A stale frame answers nothing, but a fault it reports is believed: stopping is always safe.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "talus/device/drivers/feedback.hpp"
#include "talus/device/safety/sent_frame.hpp"

namespace talus::device {

struct FeedbackJudgeSettings {
    double stroke_min_m = 0.0;
    double stroke_max_m = 0.0;
    /// How far outside the stroke a measured length may be (the tracking bound: sensor noise, a leg at its
    /// stop).
    double length_margin_m = 0.003;
    /// Session seconds per wall second (the device's clock runs on session time).
    double time_scale = 1.0;
    /// Session seconds the device's clock may run ahead of the host's elapsed time between two answers:
    /// the watchdog bound plus two periods (see streamer).
    double clock_slack_s = 0.12;
};

class FeedbackJudge {
  public:
    using Clock = std::chrono::steady_clock;
    /// The latest device time believed: 2^53 microseconds, the last a double holds to the microsecond
    /// (about 285 years of uptime), far below where TIME_US + a lead would overflow 64 bits.
    static constexpr double kMaxDeviceTime_s = 9007199254.740992;

    explicit FeedbackJudge(FeedbackJudgeSettings settings) : settings_(settings) {}

    /// Latched faults count in the answers to every frame sent after `sequence`.
    void judge_faults_after(std::uint32_t sequence) { judge_faults_after_ = sequence; }
    bool judging_faults() const { return judge_faults_after_.has_value(); }
    /// The host halted the device itself (emergency stop): a halted state is no longer news.
    void host_halted() { host_halted_ = true; }

    /// The fault in this answer (feedback.answered says to what), or nothing. read_at: when the host read it.
    std::optional<std::string> answer(const Feedback& feedback, Clock::time_point read_at);
    /// The fault a stale frame reports, or nothing.
    std::optional<std::string> stale(const Feedback& feedback) const;

  private:
    std::optional<std::string> implausible_lengths(const Feedback& feedback) const;
    std::optional<std::string> reported_fault(const Feedback& feedback, const std::string& in) const;
    std::optional<std::string> clock_problem(const Feedback& feedback, Clock::time_point read_at);

    FeedbackJudgeSettings settings_;
    std::optional<std::uint32_t> judge_faults_after_;
    bool host_halted_ = false;
    std::optional<double> previous_device_time_s_;
    Clock::time_point previous_sent_at_{};
};

}  // namespace talus::device
