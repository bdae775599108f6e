// Not a benchmark: the search that found resources/devices/paper.json (README, "The paper's geometry").
// For every (Ra, Rb, h) on a grid, the paper's orientational sweep (150 samples per axis) is run and scored
// by the squared difference, in grid steps, between its four extremes and the paper's. Prints the best 12.
//   talus_fit_paper_geometry RA_LO RA_HI RA_STEP RB_LO RB_HI RB_STEP H_LO H_HI H_STEP
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/workspace.hpp"

namespace {

using namespace talus::kinematics;

constexpr double kGridStepDeg = 180.0 / 149.0;
// psi max, theta max, theta min, phi max (section IV.B.2.b)
constexpr double kPaperExtremes[4] = {61.0067, 24.7651, -18.7248, 22.349};

struct Candidate {
    double score, base_radius_m, platform_radius_m, pivot_height_m;
    double extremes[4];
};

std::vector<double> range(const char* lo, const char* hi, const char* step) {
    std::vector<double> values;
    for (double v = std::atof(lo); v <= std::atof(hi) + 1e-9; v += std::atof(step)) {
        values.push_back(v);
    }
    return values;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 10) {
        std::fprintf(stderr, "usage: %s RA_LO RA_HI RA_STEP RB_LO RB_HI RB_STEP H_LO H_HI H_STEP\n", argv[0]);
        return 2;
    }
    std::vector<Candidate> candidates;
    for (double ra : range(argv[1], argv[2], argv[3])) {
        for (double rb : range(argv[4], argv[5], argv[6])) {
            for (double h : range(argv[7], argv[8], argv[9])) {
                DeviceProfile profile;
                profile.name = "fit";
                profile.base_radius_m = ra;
                profile.platform_radius_m = rb;
                profile.stroke_min_m = 0.165;
                profile.stroke_max_m = 0.265;
                profile.pivot_height_m = h;
                const WorkspaceResult sweep = sweep_workspace(make_mechanism(profile), {});
                if (sweep.reachable == 0) {
                    continue;
                }
                Candidate c{0.0,
                            ra,
                            rb,
                            h,
                            {sweep.axes[0].max, sweep.axes[1].max, sweep.axes[1].min, sweep.axes[2].max}};
                for (int i = 0; i < 4; ++i) {
                    c.score += std::pow((c.extremes[i] - kPaperExtremes[i]) / kGridStepDeg, 2);
                }
                candidates.push_back(c);
            }
        }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const auto& a, const auto& b) { return a.score < b.score; });
    for (std::size_t i = 0; i < std::min<std::size_t>(12, candidates.size()); ++i) {
        const Candidate& c = candidates[i];
        std::printf("score %.3f  Ra %.4f  Rb %.4f  h %.4f  psi max %.4f  theta %.4f..%.4f  phi max %.4f\n",
                    c.score, c.base_radius_m, c.platform_radius_m, c.pivot_height_m, c.extremes[0],
                    c.extremes[2], c.extremes[1], c.extremes[3]);
    }
    return 0;
}
