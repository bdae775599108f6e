#include "talus/kinematics/device_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace talus::kinematics {

std::vector<double> AngleRange::samples(double step_deg) const {
    const int steps = span_deg() > 0.0 ? std::max(1, static_cast<int>(std::ceil(span_deg() / step_deg))) : 0;
    std::vector<double> values{min_deg};
    for (int s = 1; s <= steps; ++s) {
        values.push_back(min_deg + span_deg() * s / steps);
    }
    return values;
}

const AngleRange& RangeOfMotion::axis(int index) const {
    switch (index) {
        case 0:
            return abduction;
        case 1:
            return dorsiflexion;
        case 2:
            return eversion;
    }
    throw std::out_of_range("RangeOfMotion::axis: index must be 0 (psi), 1 (theta) or 2 (phi)");
}

RangeOfMotion paper_clinical_range() {
    // Section IV.A: dorsiflexion-plantarflexion 30 to -20, abduction-adduction 10 to -10, eversion-inversion
    // 20 to -10 degrees.
    return {AngleRange{-10.0, 10.0}, AngleRange{-20.0, 30.0}, AngleRange{-10.0, 20.0}};
}

}  // namespace talus::kinematics
