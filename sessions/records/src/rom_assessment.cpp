#include "talus/sessions/rom_assessment.hpp"

#include "talus/kinematics/enum_names.hpp"

namespace talus::sessions {
namespace {

constexpr EnumNames<AssessmentSource, 2> kSourceNames{
    {{{AssessmentSource::kManual, "manual"}, {AssessmentSource::kDevice, "device"}}}};

}  // namespace

std::string_view assessment_source_name(AssessmentSource source) {
    return kSourceNames.name(source);
}

std::optional<AssessmentSource> assessment_source_from_name(std::string_view name) {
    return kSourceNames.from_name(name);
}

}  // namespace talus::sessions
