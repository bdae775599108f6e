#pragma once
// Random valid profiles and random poses for the property tests, from a fixed seed so a failure repeats.
#include <random>

#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::testing {

kinematics::DeviceProfile shipped_profile(const char* name);  // "default" or "paper"

class RandomMechanisms {
  public:
    explicit RandomMechanisms(unsigned seed) : engine_(seed) {}
    /// Radii 0.05..0.25 m, pivot 0.15..0.35 m, stroke around the neutral length, offset -50..50 deg.
    kinematics::DeviceProfile profile();
    /// Orientation within +-limit_deg per axis, position within +-0.05 m of the pivot.
    kinematics::Pose pose(const kinematics::Mechanism& mechanism, double limit_deg);
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }

  private:
    std::mt19937_64 engine_;
};

}  // namespace talus::testing
