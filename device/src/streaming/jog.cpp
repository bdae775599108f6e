#include "talus/device/streaming/jog.hpp"

namespace talus::device {

bool is_valid_jog_move(const JogMove& move) {
    return move.index >= 0 && move.index <= 2 && (move.direction == 1 || move.direction == -1);
}

std::string describe_jog_move(const JogMove& move) {
    static constexpr const char* kAngleNames[] = {"psi", "theta", "phi"};
    const std::string sign = move.direction > 0 ? " +" : " -";
    if (!is_valid_jog_move(move)) {
        return "an invalid jog move";
    }
    return move.target == JogMove::Target::kAngle ? kAngleNames[move.index] + sign
                                                  : "leg " + std::to_string(move.index + 1) + sign;
}

}  // namespace talus::device
