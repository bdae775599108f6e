#include "talus/device/safety/motion_following.hpp"

#include <algorithm>

namespace talus::device {

void MotionFollowing::Range::add(double value) {
    low = std::min(low, value);
    high = std::max(high, value);
}

std::optional<MotionNotFollowed> MotionFollowing::add(double t_s, const kinematics::LegLengths& commanded_m,
                                                      const kinematics::LegLengths& measured_m) {
    if (!open_) {
        open_ = true;
        opened_s_ = t_s;
        for (std::size_t leg = 0; leg < 3; ++leg) {
            commanded_[leg] = {commanded_m[static_cast<int>(leg)], commanded_m[static_cast<int>(leg)]};
            measured_[leg] = {measured_m[static_cast<int>(leg)], measured_m[static_cast<int>(leg)]};
        }
        return std::nullopt;
    }
    for (std::size_t leg = 0; leg < 3; ++leg) {
        commanded_[leg].add(commanded_m[static_cast<int>(leg)]);
        measured_[leg].add(measured_m[static_cast<int>(leg)]);
    }
    const double widest_m = widest_commanded_m();
    const bool long_enough =
        t_s - opened_s_ >= settings_.window_s && widest_m >= settings_.min_judged_excursion_m;
    if (!long_enough && widest_m < settings_.window_excursion_m) {
        return std::nullopt;
    }
    return judge_rest();
}

std::optional<MotionNotFollowed> MotionFollowing::judge_rest() {
    const std::optional<MotionNotFollowed> verdict = open_ ? judge_window() : std::nullopt;
    open_ = false;
    return verdict;
}

double MotionFollowing::widest_commanded_m() const {
    double widest_m = 0.0;
    for (const Range& range : commanded_) {
        widest_m = std::max(widest_m, range.span());
    }
    return widest_m;
}

std::optional<MotionNotFollowed> MotionFollowing::judge_window() const {
    std::optional<MotionNotFollowed> worst;
    for (std::size_t leg = 0; leg < 3; ++leg) {
        const double commanded_m = commanded_[leg].span();
        if (commanded_m < settings_.min_judged_excursion_m) {
            continue;
        }
        const double fraction = measured_[leg].span() / commanded_m;
        if (fraction < settings_.min_followed_fraction && (!worst || fraction < worst->followed_fraction)) {
            worst = MotionNotFollowed{static_cast<int>(leg), commanded_m, fraction};
        }
    }
    return worst;
}

}  // namespace talus::device
