#include "talus/clinic/jog_direction.hpp"

#include <QCoreApplication>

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

JogDirection jog_direction_for(int axis, double sign) {
    switch (axis) {
        case 0:
            return sign > 0.0 ? JogDirection::kAbduction : JogDirection::kAdduction;
        case 2:
            return sign > 0.0 ? JogDirection::kEversion : JogDirection::kInversion;
        default:
            return sign > 0.0 ? JogDirection::kDorsiflexion : JogDirection::kPlantarflexion;
    }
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

QString jog_direction_words(JogDirection direction) {
    static const char* const kNames[] = {QT_TRANSLATE_NOOP("talus::clinic", "dorsiflexion"),
                                         QT_TRANSLATE_NOOP("talus::clinic", "plantarflexion"),
                                         QT_TRANSLATE_NOOP("talus::clinic", "eversion"),
                                         QT_TRANSLATE_NOOP("talus::clinic", "inversion"),
                                         QT_TRANSLATE_NOOP("talus::clinic", "abduction"),
                                         QT_TRANSLATE_NOOP("talus::clinic", "adduction")};
    return QCoreApplication::translate("talus::clinic", kNames[static_cast<int>(direction)]);
}

}  // namespace talus::clinic
