#pragma once
// The host's estimate of the device's clock (protocol version 2), from the time stamps in its answers: the
// host schedules timed setpoints in device time, so it must know what the device's clock reads now.
//
// Each answer was stamped by the device (device_s) somewhere between the moment the host sent the frame it
// answers and the moment the host read it: at host time midpoint +- half the round trip. As Klipper's
// clocksync does, the offset comes from the answer with the shortest round trip among the recent ones (the
// tightest bracket), and the rate (the device's seconds per host second: its drift) from a least-squares
// line through every answer, weighted down exponentially with age (rate_time_constant_s), so one slow answer
// moves it little. The uncertainty is that answer's half round trip plus the scatter of the answers about
// the line.
#include <cstddef>
#include <deque>

namespace talus::device {

class ClockSync {
  public:
    struct Settings {
        /// How far back the shortest round trip is looked for (host seconds).
        double offset_window_s = 2.0;
        /// The age at which an answer weighs 1/e in the rate's fit (host seconds).
        double rate_time_constant_s = 30.0;
        /// The rate is fitted only once the answers span this long; before, it is taken as 1.
        double min_rate_span_s = 1.0;
    };

    ClockSync() = default;
    explicit ClockSync(Settings settings) : settings_(settings) {}

    /// An answer stamped device_s by the device, to a frame sent at host_sent_s and read at host_read_s
    /// (host seconds on one monotonic scale, read not before sent).
    void add(double host_sent_s, double host_read_s, double device_s);
    bool ready() const { return !window_.empty(); }
    /// The device's clock at host time host_s. Valid once ready().
    double device_at(double host_s) const;
    /// How far device_at may be off (seconds): the best bracket's half width plus the answers' scatter.
    double uncertainty_s() const;
    /// The device's clock against the host's, in parts per million (positive: the device runs fast).
    double drift_ppm() const { return (rate() - 1.0) * 1e6; }
    /// device_at(host_s) - host_s, the offset the host schedules with.
    double offset_s(double host_s) const { return device_at(host_s) - host_s; }
    std::size_t answers() const { return answers_; }
    /// Host seconds between the first answer and the latest: how much the rate's fit has to go on.
    double span_s() const { return last_host_s_ - first_host_s_; }

  private:
    struct Bracket {
        double host_mid_s;
        double half_round_trip_s;
        double device_s;
    };
    double rate() const;
    const Bracket& best() const;

    Settings settings_;
    std::deque<Bracket> window_;  // within offset_window_s of the latest
    std::size_t answers_ = 0;
    // The weighted sums of the rate's fit, about the first answer (for precision).
    double origin_host_s_ = 0.0;
    double origin_device_s_ = 0.0;
    double last_host_s_ = 0.0;
    double sum_w_ = 0.0, sum_x_ = 0.0, sum_y_ = 0.0, sum_xx_ = 0.0, sum_xy_ = 0.0;
    double first_host_s_ = 0.0;
    double scatter_s_ = 0.0;  // exponentially smoothed absolute residual
};

}  // namespace talus::device
