#include "talus/sessions/run_record.hpp"

#include "talus/kinematics/enum_names.hpp"

namespace talus::sessions {
namespace {

constexpr EnumNames<RunKind, 2> kRunKindNames{{{{RunKind::kPlan, "plan"}, {RunKind::kJog, "jog"}}}};

}  // namespace

std::string_view run_kind_name(RunKind kind) {
    return kRunKindNames.name(kind);
}

std::optional<RunKind> run_kind_from_name(std::string_view name) {
    return kRunKindNames.from_name(name);
}

}  // namespace talus::sessions
