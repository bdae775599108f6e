#include "talus/kinematics/foot_side.hpp"

namespace talus::kinematics {
namespace {

AngleRange signed_range(const AngleRange& range, double sign) {
    return sign > 0.0 ? range : AngleRange{-range.max_deg, -range.min_deg};
}

}  // namespace

RangeOfMotion platform_range(const RangeOfMotion& clinical, FootSide side) {
    const Angles signs = clinical_to_platform_signs(side);
    return {signed_range(clinical.abduction, signs[kPsi]), signed_range(clinical.dorsiflexion, signs[kTheta]),
            signed_range(clinical.eversion, signs[kPhi])};
}

}  // namespace talus::kinematics
