#pragma once
// The jog controls a clinician holds: one direction of one of the foot's axes, named as the clinic names it.
// The platform's move for it depends on the foot on the platform (kinematics/foot_side.hpp): for a right
// foot, eversion turns the platform by +phi; for a left one, by -phi.
#include <array>

#include <QString>

#include "talus/device/streaming/jog.hpp"
#include "talus/kinematics/foot_side.hpp"

namespace talus::clinic {

enum class JogDirection { kDorsiflexion, kPlantarflexion, kEversion, kInversion, kAbduction, kAdduction };

inline constexpr std::array<JogDirection, 6> kJogDirections{
    JogDirection::kDorsiflexion, JogDirection::kPlantarflexion, JogDirection::kEversion,
    JogDirection::kInversion,    JogDirection::kAbduction,      JogDirection::kAdduction};

/// The foot's axis it moves (kinematics' order: 0 abduction, 1 dorsiflexion, 2 eversion).
int jog_axis(JogDirection direction);
/// +1 for dorsiflexion, eversion and abduction (each axis's positive clinical sign), -1 for the others.
int jog_sign(JogDirection direction);
/// The direction of `axis` whose sign is `sign` (> 0: dorsiflexion, eversion, abduction; otherwise the
/// others).
JogDirection jog_direction_for(int axis, double sign);
/// The platform's jog move that turns this foot in this direction.
device::JogMove device_jog_move(JogDirection direction, kinematics::FootSide side);
/// "dorsiflexion", ..., "adduction" (stable names for events and JSON).
const char* jog_direction_name(JogDirection direction);
/// The same name in the language of the moment.
QString jog_direction_words(JogDirection direction);

}  // namespace talus::clinic
