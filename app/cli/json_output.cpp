#include "json_output.hpp"

namespace talus::cli {

nlohmann::json to_json(const kinematics::PoseViolation& violation) {
    nlohmann::json out{{"limit", kinematics::limit_name(violation.limit)},
                       {"message", kinematics::describe(violation)}};
    if (violation.leg >= 0) {
        out["leg"] = violation.leg + 1;
        out["value"] = violation.value;
        out["bound"] = violation.bound;
    }
    return out;
}

nlohmann::json to_json(const kinematics::AxisDistribution& d) {
    nlohmann::json quantiles;
    for (std::size_t q = 0; q < d.quantiles.size(); ++q) {
        quantiles[std::to_string(static_cast<int>(kinematics::AxisDistribution::kQuantileLevels[q] * 100))] =
            d.quantiles[q];
    }
    return {{"min", d.min},
            {"max", d.max},
            {"quantiles", quantiles},
            {"histogram", {{"lo", d.histogram_lo}, {"hi", d.histogram_hi}, {"density", d.density}}}};
}

nlohmann::json vector_json(const Eigen::Vector3d& vector) {
    return {vector[0], vector[1], vector[2]};
}

}  // namespace talus::cli
