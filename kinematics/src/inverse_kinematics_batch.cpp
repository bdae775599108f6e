#include "talus/kinematics/inverse_kinematics_batch.hpp"

#include <stdexcept>

#include "talus/kinematics/inverse_kinematics_geometric.hpp"
#include "talus/kinematics/inverse_kinematics_screw.hpp"

namespace talus::kinematics {

void inverse_kinematics_batch(const Mechanism& mechanism, std::span<const Pose> poses,
                              std::span<LegLengths> lengths, IkMethod method) {
    if (poses.size() != lengths.size()) {
        throw std::invalid_argument("inverse_kinematics_batch: poses and lengths differ in size");
    }
    for (std::size_t i = 0; i < poses.size(); ++i) {
        lengths[i] = method == IkMethod::kScrew ? inverse_kinematics_screw(mechanism, poses[i])
                                                : inverse_kinematics_geometric(mechanism, poses[i]);
    }
}

}  // namespace talus::kinematics
