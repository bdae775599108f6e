#include "talus/clinic/jog_direction.hpp"

namespace talus::clinic {

int jog_axis(JogDirection direction) {
    switch (direction) {
        case JogDirection::kAbduction:
        case JogDirection::kAdduction:
            return 0;
        case JogDirection::kDorsiflexion:
        case JogDirection::kPlantarflexion:
            return 1;
        case JogDirection::kEversion:
        case JogDirection::kInversion:
            return 2;
    }
    return 1;
}

int jog_sign(JogDirection direction) {
    return direction == JogDirection::kDorsiflexion || direction == JogDirection::kEversion ||
                   direction == JogDirection::kAbduction
               ? 1
               : -1;
}

device::JogMove device_jog_move(JogDirection direction, kinematics::FootSide side) {
    const int axis = jog_axis(direction);
    const double platform_sign = kinematics::clinical_to_platform_signs(side)[axis];
    return device::JogMove{device::JogMove::Target::kAngle, axis,
                           platform_sign * jog_sign(direction) > 0.0 ? 1 : -1};
}

const char* jog_direction_name(JogDirection direction) {
    switch (direction) {
        case JogDirection::kDorsiflexion:
            return "dorsiflexion";
        case JogDirection::kPlantarflexion:
            return "plantarflexion";
        case JogDirection::kEversion:
            return "eversion";
        case JogDirection::kInversion:
            return "inversion";
        case JogDirection::kAbduction:
            return "abduction";
        case JogDirection::kAdduction:
            return "adduction";
    }
    return "unknown";
}

}  // namespace talus::clinic
