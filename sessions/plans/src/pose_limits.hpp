#pragma once
// Internal: the limits that depend on the pose alone (stroke, joints, reachability, the actuators' force
// rating, the ankle's axis shift, the singularity margin), checked a hair inside the device's own so that the
// validator is never the looser of it and the driver-side limiter. The checker applies them to every sample,
// the suggestions to every pose they try.
#include <vector>

#include <Eigen/Core>

#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"
#include "talus/sessions/limit.hpp"

namespace talus::sessions::detail {

/// One sample's breach of one limit, before consecutive samples are merged.
struct Breach {
    Limit limit;
    int leg = -1;
    int axis = -1;
    double value = 0.0;
    double bound = 0.0;
    const char* unit = "";
    bool between_samples = false;  // actuator speed from one sample to the next, not at the sample
    double excess() const;
};

/// The condition bound the validator applies: the one asked for, but never looser than what the limiter's
/// forward kinematics accepts (its 1-norm condition number is at most 3 times the 2-norm one used here).
double effective_condition_bound(double asked);

class PoseLimits {
  public:
    /// `ankle_axis_height_m`: the patient's, else the mechanism's (the ankle shift limit).
    PoseLimits(const kinematics::Mechanism& mechanism, double condition_bound, double ankle_axis_height_m);

    /// Appends what the pose breaks.
    void collect(const kinematics::Angles& angles_rad, std::vector<Breach>& breaches) const;
    bool passes(const Eigen::Vector3d& angles_deg) const;

  private:
    double profile_bound(Limit limit, double narrowed_bound) const;
    /// The profile's force rating against the worst leg force of a session at the pose.
    void collect_force(const kinematics::Angles& angles_rad, std::vector<Breach>& breaches) const;
    /// The profile's clinical bound against how far the ankle's axis moves from its neutral place.
    void collect_ankle_shift(const kinematics::Angles& angles_rad, std::vector<Breach>& breaches) const;
    bool clearly_within_condition_bound(const Eigen::Matrix3d& jacobian) const;

    const kinematics::Mechanism& mechanism_;
    kinematics::Mechanism checked_;
    double condition_bound_;
    double ankle_axis_height_m_;
};

}  // namespace talus::sessions::detail
