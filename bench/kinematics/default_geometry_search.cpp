// Not a benchmark: the search behind resources/devices/default.json (README, "The default device").
// Every candidate must cover the paper's clinical range at every combination (5 degree grid) with at least
// 10 mm of stroke to spare and joint angles within 45 degrees; candidates are ranked by the worst condition
// number of the orientation Jacobian inside the range. Prints the best 25.
#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/jacobian.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/range_grid.hpp"
#include "talus/kinematics/range_of_motion_check.hpp"

namespace {

using namespace talus::kinematics;

struct Candidate {
    double worst_condition;
    DeviceProfile profile;
    double spare_m;
};

double worst_condition_in(const Mechanism& mechanism, const RangeOfMotion& range) {
    double worst = 0.0;
    for_each_pose_in(range, 5.0, [&](const Eigen::Vector3d& deg) {
        const Pose pose = device_pose(mechanism, angles_from_degrees(deg[0], deg[1], deg[2]));
        worst = std::max(worst, conditioning(orientation_jacobian(mechanism, pose)).condition_number);
    });
    return worst;
}

}  // namespace

int main() {
    const RangeOfMotion range = paper_clinical_range();
    const std::vector<std::pair<double, double>> strokes{
        {0.25, 0.40}, {0.22, 0.37}, {0.20, 0.35}, {0.165, 0.265}};
    std::vector<Candidate> candidates;
    for (const auto& [stroke_min, stroke_max] : strokes) {
        for (double ra = 0.08; ra <= 0.2001; ra += 0.01) {
            for (double rb = 0.09; rb <= 0.1301; rb += 0.01) {
                for (double h = stroke_min; h <= stroke_max; h += 0.005) {
                    for (double offset : {20.0, 30.0, 40.0, 50.0}) {
                        DeviceProfile p;
                        p.name = "search";
                        p.base_radius_m = ra;
                        p.platform_radius_m = rb;
                        p.stroke_min_m = stroke_min;
                        p.stroke_max_m = stroke_max;
                        p.pivot_height_m = h;
                        p.platform_joint_offset_deg = offset;
                        p.universal_joint_max_deg = 45.0;
                        p.spherical_joint_max_deg = 45.0;
                        const Mechanism mechanism = make_mechanism(p);
                        const RangeOfMotionReport report = check_range_of_motion(mechanism, range, 5.0);
                        if (report.covered() && report.min_stroke_spare_m >= 0.010) {
                            candidates.push_back(
                                {worst_condition_in(mechanism, range), p, report.min_stroke_spare_m});
                        }
                    }
                }
            }
        }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const auto& a, const auto& b) { return a.worst_condition < b.worst_condition; });
    std::printf("%zu candidates cover the range\n", candidates.size());
    for (std::size_t i = 0; i < std::min<std::size_t>(25, candidates.size()); ++i) {
        const Candidate& c = candidates[i];
        std::printf(
            "condition %.2f  stroke %.3f-%.3f  Ra %.3f  Rb %.3f  pivot %.3f  offset %.0f  spare %.4f m\n",
            c.worst_condition, c.profile.stroke_min_m, c.profile.stroke_max_m, c.profile.base_radius_m,
            c.profile.platform_radius_m, c.profile.pivot_height_m, c.profile.platform_joint_offset_deg,
            c.spare_m);
    }
    return 0;
}
