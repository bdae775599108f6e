#include "talus/sessions/plan_json.hpp"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <nlohmann/json.hpp>

namespace talus::sessions {
namespace {

using nlohmann::json;

constexpr double kMaxAngleDeg = 90.0;  // beyond this no ankle and no Euler-angle convention make sense
constexpr double kMaxRateHz = 2000.0;
constexpr int kMaxRepetitions = 1000;

std::string type_name(const json& value) {
    return value.type_name();
}

std::string format_number(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
}

/// One JSON object being read: every member must be consumed, so that an unknown field is an error.
class ObjectReader {
  public:
    ObjectReader(const json& object, std::string path) : object_(object), path_(std::move(path)) {
        if (!object_.is_object()) {
            throw PlanError(path_, "expected an object, got " + type_name(object_));
        }
    }

    std::string field_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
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
            throw PlanError(field_path(key), "expected a number, got " + type_name(*value));
        }
        return value->get<double>();
    }

    double required_number(const std::string& key) {
        const auto value = number(key);
        if (!value) {
            throw PlanError(field_path(key), "missing");
        }
        return *value;
    }

    std::optional<int> integer(const std::string& key) {
        const json* value = find(key);
        if (value == nullptr) {
            return std::nullopt;
        }
        if (!value->is_number_integer()) {
            throw PlanError(field_path(key), "expected a whole number, got " +
                                                 (value->is_number() ? value->dump() : type_name(*value)));
        }
        const auto wide = value->get<long long>();
        if (wide < -1000000 || wide > 1000000) {
            throw PlanError(field_path(key), "out of range: " + value->dump());
        }
        return static_cast<int>(wide);
    }

    std::optional<std::string> string(const std::string& key) {
        const json* value = find(key);
        if (value == nullptr) {
            return std::nullopt;
        }
        if (!value->is_string()) {
            throw PlanError(field_path(key), "expected a string, got " + type_name(*value));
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
            throw PlanError(field_path(key), "expected [from, to] in degrees, got " + value->dump());
        }
        return DegreeRange{(*value)[0].get<double>(), (*value)[1].get<double>()};
    }

    /// Throws for the first member that no reader asked for.
    void finish() const {
        for (const auto& [key, value] : object_.items()) {
            if (std::find(used_.begin(), used_.end(), key) == used_.end()) {
                throw PlanError(field_path(key), "unknown field");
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
                        "unknown movement '" + movement +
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
            if (!keyframes->is_array()) {
                throw PlanError(reader.field_path("keyframes"),
                                "expected an array, got " + type_name(*keyframes));
            }
            for (std::size_t i = 0; i < keyframes->size(); ++i) {
                exercise.keyframes.push_back(read_keyframe(
                    (*keyframes)[i], reader.field_path("keyframes") + "[" + std::to_string(i) + "]"));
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
    exercise.repetitions = reader.integer("repetitions").value_or(1);
    exercise.hold_s = reader.number("hold_s").value_or(0.0);
    exercise.rest_s = reader.number("rest_s").value_or(0.0);
    if (const auto profile = reader.string("profile")) {
        const auto parsed = profile_from_name(*profile);
        if (!parsed) {
            throw PlanError(reader.field_path("profile"),
                            "unknown profile '" + *profile + "' (minimum-jerk, cosine or trapezoid)");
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

void check_angle(double value_deg, const std::string& path) {
    require(std::isfinite(value_deg), path, "not a finite number");
    require(std::abs(value_deg) <= kMaxAngleDeg, path,
            format_number(value_deg) + " degrees is beyond +/-" + format_number(kMaxAngleDeg));
}

void check_range(const DegreeRange& range, const std::string& path) {
    check_angle(range.from_deg, path + "[0]");
    check_angle(range.to_deg, path + "[1]");
    require(range.from_deg != range.to_deg, path, "the range is empty (from equals to)");
}

void check_keyframes(const std::vector<Keyframe>& keyframes, const std::string& path) {
    require(keyframes.size() >= 2, path,
            "needs at least two keyframes, got " + std::to_string(keyframes.size()));
    for (std::size_t i = 0; i < keyframes.size(); ++i) {
        const std::string item = path + "[" + std::to_string(i) + "]";
        check_angle(keyframes[i].psi_deg, item + ".psi_deg");
        check_angle(keyframes[i].theta_deg, item + ".theta_deg");
        check_angle(keyframes[i].phi_deg, item + ".phi_deg");
        require(std::isfinite(keyframes[i].time_s), item + ".time_s", "not a finite number");
        if (i == 0) {
            require(keyframes[i].time_s == 0.0, item + ".time_s",
                    "the first keyframe is the start of the repetition and must be at 0, got " +
                        format_number(keyframes[i].time_s));
        } else {
            require(
                keyframes[i].time_s > keyframes[i - 1].time_s, item + ".time_s",
                "must be later than the keyframe before (" + format_number(keyframes[i - 1].time_s) + " s)");
        }
    }
}

void check_exercise(const Exercise& exercise, const std::string& path) {
    switch (exercise.movement) {
        case Movement::kCircumduction:
            check_range(exercise.dorsiflexion_range, path + ".dorsiflexion_deg");
            check_range(exercise.eversion_range, path + ".eversion_deg");
            break;
        case Movement::kKeyframes:
            check_keyframes(exercise.keyframes, path + ".keyframes");
            break;
        default:
            check_angle(exercise.from_deg, path + ".from_deg");
            check_angle(exercise.to_deg, path + ".to_deg");
            require(exercise.from_deg != exercise.to_deg, path + ".to_deg",
                    "equals from_deg: nothing would move");
            break;
    }
    if (exercise.movement != Movement::kKeyframes) {
        require(
            std::isfinite(exercise.speed_deg_s) && exercise.speed_deg_s > 0.0, path + ".speed_deg_s",
            "must be a positive number of degrees per second, got " + format_number(exercise.speed_deg_s));
    }
    require(
        exercise.repetitions >= 1 && exercise.repetitions <= kMaxRepetitions, path + ".repetitions",
        "must be 1.." + std::to_string(kMaxRepetitions) + ", got " + std::to_string(exercise.repetitions));
    require(std::isfinite(exercise.hold_s) && exercise.hold_s >= 0.0, path + ".hold_s",
            "must be zero or more seconds, got " + format_number(exercise.hold_s));
    require(std::isfinite(exercise.rest_s) && exercise.rest_s >= 0.0, path + ".rest_s",
            "must be zero or more seconds, got " + format_number(exercise.rest_s));
    if (exercise.profile == MotionProfile::kTrapezoid) {
        require(exercise.accel_deg_s2.has_value(), path + ".accel_deg_s2",
                "missing (a trapezoid profile needs it)");
        require(std::isfinite(*exercise.accel_deg_s2) && *exercise.accel_deg_s2 > 0.0, path + ".accel_deg_s2",
                "must be a positive number of degrees per second squared, got " +
                    format_number(*exercise.accel_deg_s2));
    } else {
        require(!exercise.accel_deg_s2.has_value(), path + ".accel_deg_s2",
                "only a trapezoid profile uses an acceleration");
    }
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

void check_plan(const SessionPlan& plan) {
    require(!plan.name.empty(), "name", "must not be empty");
    if (plan.patient_code) {
        require(!plan.patient_code->empty(), "patient", "must not be empty (leave it out for a template)");
    }
    require(std::isfinite(plan.rate_hz) && plan.rate_hz >= 1.0 && plan.rate_hz <= kMaxRateHz, "rate_hz",
            "must be 1.." + format_number(kMaxRateHz) + " Hz, got " + format_number(plan.rate_hz));
    require(
        std::isfinite(plan.transition_speed_deg_s) && plan.transition_speed_deg_s > 0.0,
        "transition_speed_deg_s",
        "must be a positive number of degrees per second, got " + format_number(plan.transition_speed_deg_s));
    if (plan.warm_up) {
        require(plan.warm_up->repetitions >= 1 && plan.warm_up->repetitions <= kMaxRepetitions,
                "warm_up.repetitions", "must be 1.." + std::to_string(kMaxRepetitions));
        require(std::isfinite(plan.warm_up->range_fraction) && plan.warm_up->range_fraction > 0.0 &&
                    plan.warm_up->range_fraction <= 1.0,
                "warm_up.range_fraction",
                "must be in (0, 1], got " + format_number(plan.warm_up->range_fraction));
    }
    require(!plan.exercises.empty(), "exercises", "a plan needs at least one exercise");
    for (std::size_t i = 0; i < plan.exercises.size(); ++i) {
        check_exercise(plan.exercises[i], "exercises[" + std::to_string(i) + "]");
    }
}

SessionPlan parse_plan(std::string_view json_text) {
    json document;
    try {
        document = json::parse(json_text.begin(), json_text.end());
    } catch (const json::parse_error& error) {
        throw PlanError("", std::string("not valid JSON: ") + error.what());
    }
    ObjectReader reader(document, "");
    const auto format = reader.string("format");
    require(format.has_value(), "format", "missing (a plan file starts with \"format\": \"talus-plan\")");
    require(*format == "talus-plan", "format", "expected \"talus-plan\", got \"" + *format + "\"");
    const auto version = reader.integer("version");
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
        parsed.repetitions = warm_reader.integer("repetitions").value_or(parsed.repetitions);
        parsed.range_fraction = warm_reader.number("range_fraction").value_or(parsed.range_fraction);
        warm_reader.finish();
        plan.warm_up = parsed;
    }
    plan.source = reader.string("source").value_or("");
    plan.notes = reader.string("notes").value_or("");
    const json* exercises = reader.find("exercises");
    require(exercises != nullptr, "exercises", "missing");
    require(exercises->is_array(), "exercises", "expected an array, got " + type_name(*exercises));
    for (std::size_t i = 0; i < exercises->size(); ++i) {
        plan.exercises.push_back(read_exercise((*exercises)[i], "exercises[" + std::to_string(i) + "]"));
    }
    reader.finish();
    check_plan(plan);
    return plan;
}

SessionPlan load_plan(const std::filesystem::path& file) {
    std::ifstream stream(file, std::ios::binary);
    if (!stream) {
        throw PlanError("", file.string() + ": cannot be read (missing or not permitted)");
    }
    std::ostringstream text;
    text << stream.rdbuf();
    return parse_plan(text.str());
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
