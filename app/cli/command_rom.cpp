// talus-cli rom: does the device reach every combination of its clinical range, with how much to spare.
#include <ostream>

#include <nlohmann/json.hpp>

#include "argument_list.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "profile_option.hpp"
#include "side_option.hpp"
#include "talus/kinematics/foot_side.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/range_of_motion_check.hpp"

namespace talus::cli {

int run_rom(const std::vector<std::string>& words, CommandContext& context) {
    const ArgumentList arguments(words);
    arguments.allow_only({"profile", "step", "side"});
    const double step = parse_number(arguments.option_or("step", "1"), "--step");
    if (step <= 0.0 || step > 30.0) {
        throw UsageError("--step must be in (0, 30] degrees");
    }
    const kinematics::DeviceProfile profile = profile_from_option(arguments);
    // The clinical range is the foot's; on the platform it is mirrored for each foot (foot_side.hpp), and
    // the layout is not mirror-symmetric. Without --side both feet are checked and the one with less to
    // spare is reported.
    std::vector<kinematics::FootSide> feet(kinematics::kBothFeet.begin(), kinematics::kBothFeet.end());
    if (const auto side = side_option(arguments)) {
        feet = {*side};
    }
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile);
    kinematics::RangeOfMotionReport report;
    kinematics::FootSide reported = feet.front();
    bool all_covered = true;
    for (std::size_t f = 0; f < feet.size(); ++f) {
        kinematics::RangeOfMotionReport foot = kinematics::check_range_of_motion(
            mechanism, kinematics::platform_range(profile.clinical_range(), feet[f]), step);
        all_covered = all_covered && foot.covered();
        const bool worse = foot.covered() != report.covered()
                               ? !foot.covered()
                               : foot.min_stroke_spare_m < report.min_stroke_spare_m;
        if (f == 0 || worse) {
            report = std::move(foot);
            reported = feet[f];
        }
    }
    // The range as the foot's, whichever foot is reported.
    report.range = profile.clinical_range();
    const auto range_json = [](const kinematics::AngleRange& r) {
        return nlohmann::json{r.min_deg, r.max_deg};
    };
    nlohmann::json out{
        {"profile", profile.name},
        {"covered", all_covered},
        {"side", feet.size() > 1 ? "both" : std::string(kinematics::kFootSideNames.name(reported))},
        {"foot_reported", std::string(kinematics::kFootSideNames.name(reported))},
        {"range_source", profile.rom ? "profile" : "paper"},
        {"range_deg",
         {{"abduction", range_json(report.range.abduction)},
          {"dorsiflexion", range_json(report.range.dorsiflexion)},
          {"eversion", range_json(report.range.eversion)}}},
        {"grid_step_deg", report.grid_step_deg},
        {"poses_checked", report.poses_checked},
        {"poses_unreachable", report.poses_unreachable},
        {"movement_alone_covered",
         {{"abduction", report.axis_alone_covered[0]},
          {"dorsiflexion", report.axis_alone_covered[1]},
          {"eversion", report.axis_alone_covered[2]}}},
        {"min_stroke_spare_m", report.min_stroke_spare_m},
        {"tightest_pose_deg", vector_json(report.tightest_pose_deg)},
        {"length_range_m", {report.min_length_m, report.max_length_m}}};
    if (report.first_unreachable_deg) {
        nlohmann::json why = nlohmann::json::array();
        for (const auto& violation : report.first_unreachable_violations) {
            why.push_back(to_json(violation));
        }
        out["first_unreachable"] = {{"pose_deg", vector_json(*report.first_unreachable_deg)},
                                    {"violations", why}};
    }
    context.out << out.dump(2) << "\n";
    return all_covered ? kAnswered : kAnswerIsNo;
}

}  // namespace talus::cli
