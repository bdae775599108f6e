#pragma once
// Whether the legs' measured motion follows the commanded one. The tracking bound (a measured length more
// than tracking_error_max_m from where it was commanded) catches a stall in a large motion, but a motion
// smaller than the bound (a gentle +-1 degree warm-up moves a leg a millimetre or two) would "complete" on
// a platform that never moved. So the motion is judged as well as the position: in windows, each leg's
// measured excursion (the range its measured lengths span) must be at least min_followed_fraction of its
// commanded excursion.
//
// Excursions, not a least-squares slope of measured on commanded: a drive's lag lowers the slope by the
// cosine of its phase (a fast, small circumduction on the simulated drive made 47 % of its slope), while the
// range a lagging leg covers is the commanded one less at most the lag's distance. A window is long against
// the lag: it closes once window_s has passed with some leg commanded over min_judged_excursion_m, or once
// a leg has been commanded over window_excursion_m (several tracking bounds, which a lagging leg's error
// stays within). A leg commanded less than min_judged_excursion_m in a window is not judged: below that,
// sensor noise and a drive's dead band can pass for motion. What is left open when a run completes is
// judged by judge_rest().
//
// Pure arithmetic on the times and lengths handed in; no clock, no I/O.
#include <array>
#include <optional>

#include "talus/kinematics/pose.hpp"

namespace talus::device {

struct MotionFollowingSettings {
    double min_judged_excursion_m = 0.0005;
    double window_s = 5.0;
    double window_excursion_m = 0.012;
    double min_followed_fraction = 0.5;
};

/// A leg that did not follow: how far it was commanded in the window, and what fraction of that it made.
struct MotionNotFollowed {
    int leg = 0;  // 0..2
    double commanded_excursion_m = 0.0;
    double followed_fraction = 0.0;
};

class MotionFollowing {
  public:
    explicit MotionFollowing(MotionFollowingSettings settings = {}) : settings_(settings) {}

    /// One measurement at time t_s (any monotonic seconds) against where the legs were commanded to be
    /// then. Returns the leg that did not follow when this closes a window in which one did not.
    std::optional<MotionNotFollowed> add(double t_s, const kinematics::LegLengths& commanded_m,
                                         const kinematics::LegLengths& measured_m);
    /// The motion since the last window closed (a run completing); starts a new window.
    std::optional<MotionNotFollowed> judge_rest();

  private:
    struct Range {
        double low = 0.0, high = 0.0;
        double span() const { return high - low; }
        void add(double value);
    };
    std::optional<MotionNotFollowed> judge_window() const;
    double widest_commanded_m() const;

    MotionFollowingSettings settings_;
    bool open_ = false;
    double opened_s_ = 0.0;
    std::array<Range, 3> commanded_{};
    std::array<Range, 3> measured_{};
};

}  // namespace talus::device
