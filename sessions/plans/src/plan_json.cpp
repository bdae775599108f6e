#include "talus/sessions/plan_json.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <new>
#include <sstream>
#include <system_error>

#include "plan_fields_check.hpp"
#include "plan_text_check.hpp"
#include "talus/kinematics/json_reader.hpp"
#include "talus/sessions/plan_limits.hpp"
#include "trajectory_segments.hpp"

namespace talus::sessions {
namespace {

using nlohmann::json;

constexpr kinematics::JsonLimits kPlanJsonLimits{64, kMaxPlanFileBytes, 1'000'000};

std::string index_path(const std::string& path, std::size_t index) {
    return path + "[" + std::to_string(index) + "]";
}

/// One JSON object being read: every member must be consumed, so that an unknown field is an error.
class ObjectReader {
  public:
    ObjectReader(const json& object, std::string path) : object_(object), path_(std::move(path)) {
        if (!object_.is_object()) {
            throw PlanError(path_, "expected an object, got " + kinematics::describe_json_value(object_));
        }
    }

    std::string field_path(const std::string& key) const { return kinematics::json_member_path(path_, key); }
    bool has(const std::string& key) const { return object_.contains(key); }

    const json* find(const std::string& key) {
        const auto found = object_.find(key);
        if (found == object_.end()) {
            return nullptr;
        }
        used_.push_back(key);
        return &*found;
    }

    std::optional<double> number(const std::string& key) {
        const json* value = find(key);
        if (value == nullptr) {
            return std::nullopt;
        }
        if (!value->is_number()) {
            throw PlanError(field_path(key),
                            "expected a number, got " + kinematics::describe_json_value(*value));
        }
        return value->get<double>();  // finite: the reader refuses numbers beyond a double's range
    }

    double required_number(const std::string& key) {
        const auto value = number(key);
        if (!value) {
            throw PlanError(field_path(key), "missing");
        }
        return *value;
    }

    /// A whole number in [min, max]; checked before it is narrowed to an int.
    std::optional<int> integer(const std::string& key, int min, int max) {
        const json* value = find(key);
        if (value == nullptr) {
            return std::nullopt;
        }
        if (!value->is_number_integer()) {
            throw PlanError(field_path(key),
                            "expected a whole number, got " + kinematics::describe_json_value(*value));
        }
        bool in_range = false;
        if (value->is_number_unsigned()) {
            const auto whole = value->get<std::uint64_t>();
            in_range = max >= 0 && whole <= static_cast<std::uint64_t>(max) &&
                       (min <= 0 || whole >= static_cast<std::uint64_t>(min));
        } else {
            const auto whole = value->get<std::int64_t>();
            in_range = whole >= min && whole <= max;
        }
        if (!in_range) {
            throw PlanError(field_path(key), "must be " + std::to_string(min) + ".." + std::to_string(max) +
                                                 ", got " + value->dump());
        }
        return static_cast<int>(value->get<std::int64_t>());
    }

    std::optional<std::string> string(const std::string& key) {
        const json* value = find(key);
        if (value == nullptr) {
            return std::nullopt;
        }
        if (!value->is_string()) {
            throw PlanError(field_path(key),
                            "expected a string, got " + kinematics::describe_json_value(*value));
        }
        return value->get<std::string>();
    }

    std::string required_string(const std::string& key) {
        auto value = string(key);
        if (!value) {
            throw PlanError(field_path(key), "missing");
        }
        return *value;
    }

    std::optional<DegreeRange> range(const std::string& key) {
        const json* value = find(key);
        if (value == nullptr) {
            return std::nullopt;
        }
        if (!value->is_array() || value->size() != 2 || !(*value)[0].is_number() ||
            !(*value)[1].is_number()) {
            throw PlanError(field_path(key),
                            "expected [from, to] in degrees, got " + kinematics::describe_json_value(*value));
        }
        return DegreeRange{(*value)[0].get<double>(), (*value)[1].get<double>()};
    }

    /// An array of at most max_items items (checked before any is read).
    const json& array(const json& value, const std::string& key, std::size_t max_items, const char* items) {
        if (!value.is_array()) {
            throw PlanError(field_path(key),
                            "expected an array, got " + kinematics::describe_json_value(value));
        }
        if (value.size() > max_items) {
            throw PlanError(field_path(key), "has " + std::to_string(value.size()) + " " + items +
                                                 "; a plan has at most " + std::to_string(max_items));
        }
        return value;
    }

    /// Throws for the first member that no reader asked for.
    void finish() const {
        for (const auto& [key, value] : object_.items()) {
            if (std::find(used_.begin(), used_.end(), key) == used_.end()) {
                throw PlanError(field_path(kinematics::json_text_excerpt(key)), "unknown field");
            }
        }
    }

  private:
    const json& object_;
    std::string path_;
    std::vector<std::string> used_;
};

void refuse_fields(const ObjectReader& reader, std::initializer_list<const char*> keys,
                   std::string_view movement) {
    for (const char* key : keys) {
        if (reader.has(key)) {
            throw PlanError(reader.field_path(key), "not used by a " + std::string(movement) + " exercise");
        }
    }
}

Keyframe read_keyframe(const json& value, const std::string& path) {
    ObjectReader reader(value, path);
    Keyframe keyframe;
    keyframe.psi_deg = reader.number("psi_deg").value_or(0.0);
    keyframe.theta_deg = reader.number("theta_deg").value_or(0.0);
    keyframe.phi_deg = reader.number("phi_deg").value_or(0.0);
    keyframe.time_s = reader.required_number("time_s");
    reader.finish();
    return keyframe;
}

Exercise read_exercise(const json& value, const std::string& path) {
    ObjectReader reader(value, path);
    Exercise exercise;
    const std::string movement = reader.required_string("movement");
    const auto parsed_movement = movement_from_name(movement);
    if (!parsed_movement) {
        throw PlanError(reader.field_path("movement"),
                        "unknown movement '" + kinematics::json_text_excerpt(movement) +
                            "' (dorsiflexion, eversion, abduction, circumduction or keyframes)");
    }
    exercise.movement = *parsed_movement;
    switch (exercise.movement) {
        case Movement::kCircumduction:
            refuse_fields(reader, {"from_deg", "to_deg", "keyframes"}, movement);
            if (!reader.has("dorsiflexion_deg") || !reader.has("eversion_deg")) {
                throw PlanError(
                    reader.field_path(reader.has("dorsiflexion_deg") ? "eversion_deg" : "dorsiflexion_deg"),
                    "missing (a circumduction needs both dorsiflexion_deg and eversion_deg)");
            }
            exercise.dorsiflexion_range = *reader.range("dorsiflexion_deg");
            exercise.eversion_range = *reader.range("eversion_deg");
            break;
        case Movement::kKeyframes: {
            refuse_fields(reader, {"from_deg", "to_deg", "dorsiflexion_deg", "eversion_deg", "speed_deg_s"},
                          movement);
            const json* keyframes = reader.find("keyframes");
            if (keyframes == nullptr) {
                throw PlanError(reader.field_path("keyframes"), "missing");
            }
            reader.array(*keyframes, "keyframes", kMaxKeyframes, "keyframes in one exercise");
            exercise.keyframes.reserve(keyframes->size());
            for (std::size_t i = 0; i < keyframes->size(); ++i) {
                exercise.keyframes.push_back(
                    read_keyframe((*keyframes)[i], index_path(reader.field_path("keyframes"), i)));
            }
            break;
        }
        default:
            refuse_fields(reader, {"dorsiflexion_deg", "eversion_deg", "keyframes"}, movement);
            exercise.from_deg = reader.required_number("from_deg");
            exercise.to_deg = reader.required_number("to_deg");
            break;
    }
    if (exercise.movement != Movement::kKeyframes) {
        exercise.speed_deg_s = reader.required_number("speed_deg_s");
    }
    exercise.repetitions = reader.integer("repetitions", 1, kMaxRepetitions).value_or(1);
    exercise.hold_s = reader.number("hold_s").value_or(0.0);
    exercise.rest_s = reader.number("rest_s").value_or(0.0);
    if (const auto profile = reader.string("profile")) {
        const auto parsed = profile_from_name(*profile);
        if (!parsed) {
            throw PlanError(reader.field_path("profile"), "unknown profile '" +
                                                              kinematics::json_text_excerpt(*profile) +
                                                              "' (minimum-jerk, cosine or trapezoid)");
        }
        exercise.profile = *parsed;
    }
    exercise.accel_deg_s2 = reader.number("accel_deg_s2");
    exercise.notes = reader.string("notes").value_or("");
    reader.finish();
    return exercise;
}

void require(bool condition, const std::string& path, const std::string& message) {
    if (!condition) {
        throw PlanError(path, message);
    }
}

SessionPlan read_plan(const json& document, PlanText text) {
    ObjectReader reader(document, "");
    const auto format = reader.string("format");
    require(format.has_value(), "format", "missing (a plan file starts with \"format\": \"talus-plan\")");
    require(*format == "talus-plan", "format",
            "expected \"talus-plan\", got " + kinematics::describe_json_value(json(*format)));
    const auto version = reader.integer("version", 0, 1000000);
    require(version.has_value(), "version", "missing");
    require(*version == kPlanFormatVersion, "version",
            "this program reads version " + std::to_string(kPlanFormatVersion) + ", got " +
                std::to_string(*version));
    SessionPlan plan;
    plan.name = reader.required_string("name");
    plan.patient_code = reader.string("patient");
    plan.rate_hz = reader.number("rate_hz").value_or(plan.rate_hz);
    plan.transition_speed_deg_s =
        reader.number("transition_speed_deg_s").value_or(plan.transition_speed_deg_s);
    if (const json* warm_up = reader.find("warm_up")) {
        ObjectReader warm_reader(*warm_up, "warm_up");
        WarmUp parsed;
        parsed.repetitions =
            warm_reader.integer("repetitions", 1, kMaxRepetitions).value_or(parsed.repetitions);
        parsed.range_fraction = warm_reader.number("range_fraction").value_or(parsed.range_fraction);
        warm_reader.finish();
        plan.warm_up = parsed;
    }
    plan.source = reader.string("source").value_or("");
    plan.notes = reader.string("notes").value_or("");
    const json* exercises = reader.find("exercises");
    require(exercises != nullptr, "exercises", "missing");
    reader.array(*exercises, "exercises", kMaxExercises, "exercises");
    plan.exercises.reserve(exercises->size());
    for (std::size_t i = 0; i < exercises->size(); ++i) {
        plan.exercises.push_back(read_exercise((*exercises)[i], index_path("exercises", i)));
    }
    reader.finish();
    check_plan(plan, text);
    return plan;
}

json range_json(const DegreeRange& range) {
    return json::array({range.from_deg, range.to_deg});
}

json exercise_json(const Exercise& exercise) {
    json out;
    out["movement"] = std::string(movement_name(exercise.movement));
    switch (exercise.movement) {
        case Movement::kCircumduction:
            out["dorsiflexion_deg"] = range_json(exercise.dorsiflexion_range);
            out["eversion_deg"] = range_json(exercise.eversion_range);
            break;
        case Movement::kKeyframes:
            out["keyframes"] = json::array();
            for (const Keyframe& keyframe : exercise.keyframes) {
                out["keyframes"].push_back({{"psi_deg", keyframe.psi_deg},
                                            {"theta_deg", keyframe.theta_deg},
                                            {"phi_deg", keyframe.phi_deg},
                                            {"time_s", keyframe.time_s}});
            }
            break;
        default:
            out["from_deg"] = exercise.from_deg;
            out["to_deg"] = exercise.to_deg;
            break;
    }
    if (exercise.movement != Movement::kKeyframes) {
        out["speed_deg_s"] = exercise.speed_deg_s;
    }
    out["repetitions"] = exercise.repetitions;
    out["hold_s"] = exercise.hold_s;
    out["rest_s"] = exercise.rest_s;
    out["profile"] = std::string(profile_name(exercise.profile));
    if (exercise.accel_deg_s2) {
        out["accel_deg_s2"] = *exercise.accel_deg_s2;
    }
    if (!exercise.notes.empty()) {
        out["notes"] = exercise.notes;
    }
    return out;
}

}  // namespace

void check_plan(const SessionPlan& plan, PlanText text) {
    if (text == PlanText::kChecked) {
        detail::check_plan_text(plan);
    }
    detail::check_plan_fields(plan);
    // Its length (at most 4 hours) and a trapezoid's keyframe timing are only known once it is laid out.
    detail::plan_segments(plan);
}

SessionPlan parse_plan(std::string_view json_text, PlanText text) {
    json document;
    try {
        document = kinematics::parse_strict(json_text, kPlanJsonLimits);
    } catch (const kinematics::JsonReadError& error) {
        throw PlanError(error.path(), error.what());
    }
    try {
        return read_plan(document, text);
    } catch (const PlanError&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw PlanError("", "the plan is too large to hold in memory");
    } catch (const std::exception&) {
        // Every value is checked before it is used; this is the boundary that keeps library words out anyway.
        throw PlanError("", "the plan could not be read");
    }
}

SessionPlan load_plan(const std::filesystem::path& file) {
    std::error_code size_error;
    const auto size = std::filesystem::file_size(file, size_error);
    if (!size_error && size > kMaxPlanFileBytes) {
        throw PlanError("",
                        "is " + std::to_string(size) + " bytes long, more than the " +
                            std::to_string(kMaxPlanFileBytes) + " bytes a plan file may have",
                        file.string());
    }
    std::ifstream stream(file, std::ios::binary);
    if (!stream) {
        throw PlanError("", "cannot be read (missing or not permitted)", file.string());
    }
    std::ostringstream text;
    text << stream.rdbuf();
    if (stream.bad()) {
        throw PlanError("", "cannot be read (missing or not permitted)", file.string());
    }
    try {
        return parse_plan(text.str());
    } catch (const PlanError& error) {
        throw PlanError(error.path(), error.reason(), file.string());
    }
}

std::string plan_to_json(const SessionPlan& plan) {
    json out;
    out["format"] = "talus-plan";
    out["version"] = kPlanFormatVersion;
    out["name"] = plan.name;
    if (plan.patient_code) {
        out["patient"] = *plan.patient_code;
    }
    out["rate_hz"] = plan.rate_hz;
    out["transition_speed_deg_s"] = plan.transition_speed_deg_s;
    if (plan.warm_up) {
        out["warm_up"] = {{"repetitions", plan.warm_up->repetitions},
                          {"range_fraction", plan.warm_up->range_fraction}};
    }
    if (!plan.source.empty()) {
        out["source"] = plan.source;
    }
    if (!plan.notes.empty()) {
        out["notes"] = plan.notes;
    }
    out["exercises"] = json::array();
    for (const Exercise& exercise : plan.exercises) {
        out["exercises"].push_back(exercise_json(exercise));
    }
    return out.dump(2) + "\n";
}

}  // namespace talus::sessions
