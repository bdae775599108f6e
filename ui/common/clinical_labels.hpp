#pragma once
// The words a therapist reads for each movement: the screens never say psi, theta or phi.
#include <QString>

#include "talus/kinematics/pose.hpp"
#include "talus/kinematics/pose_check.hpp"

namespace talus::ui {

/// "Dorsiflexion / plantarflexion" and so on, for an axis of the pose convention.
QString movement_name(kinematics::Axis axis);
/// The name of the positive direction alone ("Dorsiflexion") and of the negative one ("Plantarflexion").
QString positive_movement(kinematics::Axis axis);
QString negative_movement(kinematics::Axis axis);
/// The positive direction's name for sign +1, the negative one's otherwise.
QString direction_movement(kinematics::Axis axis, int sign);
/// "12.0° dorsiflexion", "5.0° plantarflexion", "0.0° neutral" (signed angle in degrees).
QString describe_angle(kinematics::Axis axis, double angle_deg);
/// The foot's clinical angles (abduction, dorsiflexion, eversion; degrees) as one line, dorsiflexion first:
/// "12.0° dorsiflexion · 3.0° eversion · 0.0° neutral".
QString describe_pose(const kinematics::Angles& clinical_deg);
/// "-20° to 30°"
QString describe_range(double min_deg, double max_deg);
/// The kinematics core's reason for an unreachable pose, in the console's language.
QString describe_violation(const kinematics::PoseViolation& violation);

}  // namespace talus::ui
