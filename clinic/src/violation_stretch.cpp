#include "talus/clinic/violation_stretch.hpp"

#include <algorithm>
#include <numeric>

namespace talus::clinic {

std::vector<ViolationStretch> violation_stretches(const std::vector<sessions::Violation>& violations) {
    std::vector<std::size_t> order(violations.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&violations](std::size_t a, std::size_t b) {
        return violations[a].start_s < violations[b].start_s;
    });
    std::vector<ViolationStretch> stretches;
    for (const std::size_t index : order) {
        const sessions::Violation& violation = violations[index];
        if (!stretches.empty() && violation.start_s <= stretches.back().end_s) {
            ViolationStretch& current = stretches.back();
            current.end_s = std::max(current.end_s, violation.end_s);
            current.causes.push_back(index);
        } else {
            stretches.push_back({violation.start_s, violation.end_s, {index}});
        }
    }
    return stretches;
}

}  // namespace talus::clinic
