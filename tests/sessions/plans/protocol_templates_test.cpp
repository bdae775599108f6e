// Every shipped protocol template parses, says where its numbers come from, and validates against the
// shipped default device.
#include <filesystem>

#include <gtest/gtest.h>

#include "support/profiles.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/plan_validation.hpp"
#include "talus/sessions/validation_report_json.hpp"

namespace talus::sessions {
namespace {

std::vector<std::filesystem::path> templates() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(TALUS_RESOURCE_DIR) + "/protocols")) {
        if (entry.path().extension() == ".json") {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(ProtocolTemplates, ThereAreTemplatesForThePhasesOfRehabilitation) {
    EXPECT_GE(templates().size(), 3u);
}

TEST(ProtocolTemplates, EachIsATemplateThatCitesItsSource) {
    for (const auto& file : templates()) {
        const SessionPlan plan = load_plan(file);
        EXPECT_FALSE(plan.patient_code) << file << ": a template names no patient";
        EXPECT_GT(plan.source.size(), 40u) << file << ": say where the ranges and speeds come from";
    }
}

TEST(ProtocolTemplates, EachValidatesAgainstTheDefaultDeviceOnEveryLimit) {
    for (const auto& file : templates()) {
        const ValidationReport report =
            validate_plan(load_plan(file), testing::default_profile(), kinematics::FootSide::kRight);
        EXPECT_TRUE(report.valid()) << file << "\n" << validation_report_to_json(report);
    }
}

}  // namespace
}  // namespace talus::sessions
