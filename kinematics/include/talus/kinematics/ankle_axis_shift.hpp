#pragma once
// How far the ankle's own axis moves when the platform turns. The platform turns about the pivot, below the
// foot plate; the ankle turns about its own axis, above the plate. With the foot strapped to the plate, the
// point where the ankle's axis sits at neutral is carried round the pivot by the platform's rotation, so
// the foot is pulled away from (or pushed into) the shank by
//
//     d(q) = a(q) - a(0) = (R(q) - I) a_P,      a_P = (0, 0, h_plate + h_ankle) in the platform frame,
//
// with a(q) = p + R(q) a_P the ankle axis point in the base frame (p the pivot, R eq. (9)-(11) of the
// paper, h_plate the foot plate's top above the pivot, h_ankle the ankle's axis above the plate). The
// strap and the soft tissue have to absorb |d|: 2 (h_plate + h_ankle) sin(alpha / 2) for a rotation by
// alpha, about 4.4 cm at 30 degrees of dorsiflexion for an ankle 8 cm above a 5 mm plate.
// Fixed-size Eigen throughout; nothing allocates.
#include <Eigen/Core>

#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

struct AnkleAxisShift {
    Eigen::Vector3d neutral_m = Eigen::Vector3d::Zero();    // a(0), base frame
    Eigen::Vector3d displaced_m = Eigen::Vector3d::Zero();  // a(q), base frame
    /// d(q) = a(q) - a(0), base frame: what the strap has to absorb.
    Eigen::Vector3d shift_m() const { return displaced_m - neutral_m; }
    double shift_norm_m() const { return shift_m().norm(); }
};

/// a_P: the ankle axis point in the platform frame (relative to the pivot), for an ankle axis
/// `ankle_axis_height_m` above the top of the mechanism's foot plate.
Eigen::Vector3d ankle_axis_point_m(const Mechanism& mechanism, double ankle_axis_height_m);

/// The ankle axis point at neutral and at the pose `angles_rad` (the platform's angles), in the base frame.
AnkleAxisShift ankle_axis_shift(const Mechanism& mechanism, const Angles& angles_rad,
                                double ankle_axis_height_m);

}  // namespace talus::kinematics
