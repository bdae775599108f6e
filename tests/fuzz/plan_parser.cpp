// Plan files: any bytes either parse or fail with a PlanError; a plan that parses is written back by
// plan_to_json to text that parses to the same plan, and writing that plan again gives the same text.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "talus/sessions/plan_json.hpp"

namespace {

using namespace talus::sessions;
constexpr std::string_view kHarness = "plan_parser";

/// The first field where two plans differ, as "path: a != b"; empty when they are equal.
class PlanDifference {
  public:
    std::string between(const SessionPlan& a, const SessionPlan& b) {
        text("name", a.name, b.name);
        flag("patient present", a.patient_code.has_value(), b.patient_code.has_value());
        if (a.patient_code && b.patient_code) {
            text("patient", *a.patient_code, *b.patient_code);
        }
        number("rate_hz", a.rate_hz, b.rate_hz);
        number("transition_speed_deg_s", a.transition_speed_deg_s, b.transition_speed_deg_s);
        flag("warm_up present", a.warm_up.has_value(), b.warm_up.has_value());
        if (a.warm_up && b.warm_up) {
            number("warm_up.repetitions", a.warm_up->repetitions, b.warm_up->repetitions);
            number("warm_up.range_fraction", a.warm_up->range_fraction, b.warm_up->range_fraction);
        }
        text("source", a.source, b.source);
        text("notes", a.notes, b.notes);
        number("exercises.size", a.exercises.size(), b.exercises.size());
        for (std::size_t i = 0; i < a.exercises.size() && i < b.exercises.size(); ++i) {
            exercise("exercises[" + std::to_string(i) + "]", a.exercises[i], b.exercises[i]);
        }
        return first_;
    }

  private:
    void exercise(const std::string& path, const Exercise& a, const Exercise& b) {
        number(path + ".movement", static_cast<int>(a.movement), static_cast<int>(b.movement));
        number(path + ".from_deg", a.from_deg, b.from_deg);
        number(path + ".to_deg", a.to_deg, b.to_deg);
        number(path + ".dorsiflexion_deg[0]", a.dorsiflexion_range.from_deg, b.dorsiflexion_range.from_deg);
        number(path + ".dorsiflexion_deg[1]", a.dorsiflexion_range.to_deg, b.dorsiflexion_range.to_deg);
        number(path + ".eversion_deg[0]", a.eversion_range.from_deg, b.eversion_range.from_deg);
        number(path + ".eversion_deg[1]", a.eversion_range.to_deg, b.eversion_range.to_deg);
        number(path + ".keyframes.size", a.keyframes.size(), b.keyframes.size());
        for (std::size_t k = 0; k < a.keyframes.size() && k < b.keyframes.size(); ++k) {
            const std::string item = path + ".keyframes[" + std::to_string(k) + "]";
            number(item + ".psi_deg", a.keyframes[k].psi_deg, b.keyframes[k].psi_deg);
            number(item + ".theta_deg", a.keyframes[k].theta_deg, b.keyframes[k].theta_deg);
            number(item + ".phi_deg", a.keyframes[k].phi_deg, b.keyframes[k].phi_deg);
            number(item + ".time_s", a.keyframes[k].time_s, b.keyframes[k].time_s);
        }
        number(path + ".speed_deg_s", a.speed_deg_s, b.speed_deg_s);
        number(path + ".repetitions", a.repetitions, b.repetitions);
        number(path + ".hold_s", a.hold_s, b.hold_s);
        number(path + ".rest_s", a.rest_s, b.rest_s);
        number(path + ".profile", static_cast<int>(a.profile), static_cast<int>(b.profile));
        flag(path + ".accel_deg_s2 present", a.accel_deg_s2.has_value(), b.accel_deg_s2.has_value());
        if (a.accel_deg_s2 && b.accel_deg_s2) {
            number(path + ".accel_deg_s2", *a.accel_deg_s2, *b.accel_deg_s2);
        }
        text(path + ".notes", a.notes, b.notes);
    }

    template <class Number>
    void number(const std::string& path, Number a, Number b) {
        if (first_.empty() && !(a == b)) {
            std::ostringstream out;
            out.precision(17);
            out << path << ": " << a << " != " << b;
            first_ = out.str();
        }
    }
    void flag(const std::string& path, bool a, bool b) {
        number(path, static_cast<int>(a), static_cast<int>(b));
    }
    void text(const std::string& path, const std::string& a, const std::string& b) {
        if (first_.empty() && a != b) {
            first_ = path + ": " + talus::fuzz::quoted(a) + " != " + talus::fuzz::quoted(b);
        }
    }

    std::string first_;
};

std::optional<SessionPlan> parse_or_refuse(std::string_view text) {
    try {
        return parse_plan(text);
    } catch (const PlanError& error) {
#ifdef TALUS_FUZZ_CHECK_MESSAGES
        talus::fuzz::require(!talus::fuzz::has_raw_library_text(error.what()), kHarness, [&] {
            return std::string("the PlanError shows library text: ") + error.what();
        });
#endif
        return std::nullopt;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const std::optional<SessionPlan> plan = parse_or_refuse(text);
    if (!plan) {
        return 0;
    }
    const std::string written = plan_to_json(*plan);
    SessionPlan reread;
    try {
        reread = parse_plan(written);
    } catch (const PlanError& error) {
        talus::fuzz::fail(kHarness, std::string("plan_to_json wrote a plan parse_plan refuses: ") +
                                        error.what() + "\n" + written);
    }
    const std::string difference = PlanDifference().between(*plan, reread);
    talus::fuzz::require(difference.empty(), kHarness,
                         [&] { return "the round trip changed the plan: " + difference; });
    talus::fuzz::require(plan_to_json(reread) == written, kHarness,
                         [&] { return "plan_to_json wrote the re-read plan differently:\n" + written; });
    return 0;
}
