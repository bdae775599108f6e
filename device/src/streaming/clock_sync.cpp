#include "talus/device/streaming/clock_sync.hpp"

#include <algorithm>
#include <cmath>

namespace talus::device {

namespace {

/// The residuals' smoothing: about the last fifty answers.
constexpr double kScatterSmoothing = 0.02;

}  // namespace

void ClockSync::add(double host_sent_s, double host_read_s, double device_s) {
    const Bracket bracket{0.5 * (host_sent_s + host_read_s), 0.5 * std::max(0.0, host_read_s - host_sent_s),
                          device_s};
    if (answers_ == 0) {
        origin_host_s_ = bracket.host_mid_s;
        origin_device_s_ = device_s;
        first_host_s_ = bracket.host_mid_s;
        last_host_s_ = bracket.host_mid_s;
    } else {
        const double residual_s = std::abs(device_s - device_at(bracket.host_mid_s));
        scatter_s_ +=
            kScatterSmoothing * (std::max(0.0, residual_s - bracket.half_round_trip_s) - scatter_s_);
    }
    ++answers_;
    // Age the fit's sums, then add this answer with weight 1.
    const double decay =
        std::exp(-std::max(0.0, bracket.host_mid_s - last_host_s_) / settings_.rate_time_constant_s);
    last_host_s_ = std::max(last_host_s_, bracket.host_mid_s);
    const double x = bracket.host_mid_s - origin_host_s_;
    const double y = device_s - origin_device_s_;
    sum_w_ = sum_w_ * decay + 1.0;
    sum_x_ = sum_x_ * decay + x;
    sum_y_ = sum_y_ * decay + y;
    sum_xx_ = sum_xx_ * decay + x * x;
    sum_xy_ = sum_xy_ * decay + x * y;

    window_.push_back(bracket);
    while (window_.front().host_mid_s < bracket.host_mid_s - settings_.offset_window_s) {
        window_.pop_front();
    }
}

double ClockSync::rate() const {
    if (last_host_s_ - first_host_s_ < settings_.min_rate_span_s || sum_w_ <= 0.0) {
        return 1.0;
    }
    const double mean_x = sum_x_ / sum_w_;
    const double variance_x = sum_xx_ / sum_w_ - mean_x * mean_x;
    if (!(variance_x > 0.0)) {
        return 1.0;
    }
    const double covariance = sum_xy_ / sum_w_ - mean_x * (sum_y_ / sum_w_);
    const double fitted = covariance / variance_x;
    // A clock more than 1 % off is not a drift the fit should follow: the judge faults such a device.
    return std::clamp(fitted, 0.99, 1.01);
}

const ClockSync::Bracket& ClockSync::best() const {
    return *std::min_element(window_.begin(), window_.end(), [](const Bracket& a, const Bracket& b) {
        return a.half_round_trip_s < b.half_round_trip_s;
    });
}

double ClockSync::device_at(double host_s) const {
    const Bracket& anchor = best();
    return anchor.device_s + rate() * (host_s - anchor.host_mid_s);
}

double ClockSync::uncertainty_s() const {
    return best().half_round_trip_s + scatter_s_;
}

}  // namespace talus::device
