#include "talus/sessions/run_recovery_contents.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>

#include "event_args_json.hpp"
#include "run_recovery_file.hpp"
#include "talus/sessions/store_error.hpp"

namespace talus::sessions {
namespace {

using nlohmann::json;

/// Reads one recovery line's fields; every refusal names the file, the line and the field.
class LineReader {
  public:
    LineReader(const std::string& file, std::size_t number) : file_(file), number_(number) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw StoreError(file_ + " line " + std::to_string(number_) + ": " + what);
    }

    const json& field(const json& object, const char* name) const {
        if (!object.is_object() || !object.contains(name)) {
            fail(std::string("'") + name + "' is missing");
        }
        return object.at(name);
    }

    /// A finite number within [lowest, highest]: a time or a length of infinity (1e999 in the file), or of
    /// -1e300, is not one the run logged.
    double number(const json& object, const char* name, double lowest, double highest) const {
        const json& value = field(object, name);
        if (!value.is_number()) {
            fail(std::string("'") + name + "' is not a number");
        }
        const double number = value.get<double>();
        if (!std::isfinite(number)) {
            fail(std::string("'") + name + "' is not a finite number");
        }
        if (number < lowest || number > highest) {
            fail(std::string("'") + name + "' " + shown(number) + " is out of range (" + shown(lowest) +
                 " to " + shown(highest) + ")");
        }
        return number;
    }

    double time_s(const json& object, const char* name) const {
        return number(object, name, 0.0, recovery_bounds::kTimeMax_s);
    }

    std::int64_t integer(const json& object, const char* name, std::int64_t lowest,
                         std::int64_t highest) const {
        const json& value = field(object, name);
        if (!value.is_number_integer()) {
            fail(std::string("'") + name + "' is not a whole number");
        }
        // Unsigned JSON numbers above the signed range would wrap in get<std::int64_t>.
        if (value.is_number_unsigned() &&
            value.get<std::uint64_t>() >
                static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
            fail(std::string("'") + name + "' " + value.dump() + " is out of range");
        }
        const std::int64_t whole = value.get<std::int64_t>();
        if (whole < lowest || whole > highest) {
            fail(std::string("'") + name + "' " + std::to_string(whole) + " is out of range (" +
                 std::to_string(lowest) + " to " + std::to_string(highest) + ")");
        }
        return whole;
    }

    std::int64_t sequence(const json& object) const {
        return integer(object, "sequence", 0, recovery_bounds::kSequenceMax);
    }

    int small_integer(const json& object, const char* name, int lowest, int highest) const {
        return static_cast<int>(integer(object, name, lowest, highest));
    }

    std::string text(const json& object, const char* name,
                     std::size_t max_bytes = recovery_bounds::kWordMaxBytes) const {
        const json& value = field(object, name);
        if (!value.is_string()) {
            fail(std::string("'") + name + "' is not text");
        }
        const auto& words = value.get_ref<const std::string&>();
        if (words.size() > max_bytes) {
            fail(std::string("'") + name + "' is " + std::to_string(words.size()) +
                 " bytes long, more than " + std::to_string(max_bytes));
        }
        return words;
    }

    /// Three finite numbers, each within [lowest, highest].
    Eigen::Vector3d vector(const json& object, const char* name, double lowest, double highest) const {
        const json& value = field(object, name);
        if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
            !value[2].is_number()) {
            fail(std::string("'") + name + "' is not three numbers");
        }
        const Eigen::Vector3d vector(value[0].get<double>(), value[1].get<double>(), value[2].get<double>());
        if (!vector.allFinite()) {
            fail(std::string("'") + name + "' is not three finite numbers");
        }
        for (int i = 0; i < 3; ++i) {
            if (vector[i] < lowest || vector[i] > highest) {
                fail(std::string("'") + name + "' [" + std::to_string(i) + "] " + shown(vector[i]) +
                     " is out of range (" + shown(lowest) + " to " + shown(highest) + ")");
            }
        }
        return vector;
    }

    Eigen::Vector3d lengths_m(const json& object, const char* name) const {
        return vector(object, name, 0.0, recovery_bounds::kLegMax_m);
    }

    Eigen::Vector3d angles_rad(const json& object, const char* name) const {
        return vector(object, name, -recovery_bounds::kAngleMax_rad, recovery_bounds::kAngleMax_rad);
    }

    std::optional<DeviceReport> device(const json& object) const {
        if (!object.contains("device")) {
            return std::nullopt;
        }
        const json& report = object.at("device");
        return DeviceReport{number(report, "time_s", 0.0, recovery_bounds::kDeviceTimeMax_s),
                            text(report, "state"),
                            static_cast<std::uint32_t>(
                                integer(report, "fault_bits", 0, std::numeric_limits<std::uint32_t>::max()))};
    }

    LoggedSample sample(const json& object) const {
        LoggedSample sample;
        sample.sequence = sequence(object);
        TrajectorySample& c = sample.commanded;
        c.t_s = time_s(object, "t_s");
        c.exercise_index = small_integer(object, "exercise", 0, recovery_bounds::kExerciseMax);
        c.repetition = small_integer(object, "repetition", -1, recovery_bounds::kRepetitionMax);
        c.phase = static_cast<SamplePhase>(integer(object, "phase", 0, static_cast<int>(SamplePhase::kRest)));
        c.angles_rad = angles_rad(object, "angles_rad");
        c.angular_velocity_rad_s =
            vector(object, "angular_velocity_rad_s", -recovery_bounds::kAngularRateMax_rad_s,
                   recovery_bounds::kAngularRateMax_rad_s);
        c.lengths_m = lengths_m(object, "lengths_m");
        c.leg_speeds_m_s = vector(object, "leg_speeds_m_s", -recovery_bounds::kLegSpeedMax_m_s,
                                  recovery_bounds::kLegSpeedMax_m_s);
        if (object.contains("measured_lengths_m")) {
            sample.measured_lengths_m = lengths_m(object, "measured_lengths_m");
        }
        if (object.contains("measured_angles_rad")) {
            sample.measured_angles_rad = angles_rad(object, "measured_angles_rad");
        }
        sample.device = device(object);
        return sample;
    }

    Measurement measurement(const json& object) const {
        Measurement measurement;
        measurement.sequence = sequence(object);
        measurement.lengths_m = lengths_m(object, "lengths_m");
        if (object.contains("angles_rad")) {
            measurement.angles_rad = angles_rad(object, "angles_rad");
        }
        measurement.device = device(object);
        return measurement;
    }

    /// The args as strings; at most kArgsMax of them, and an event's words (message, arg names and
    /// values) at most kTextMaxBytes in all.
    EventArgs args(const json& object, std::size_t words_bytes) const {
        const json& value = object.at("args");
        if (value.is_object() && value.size() > recovery_bounds::kArgsMax) {
            fail("'args' has " + std::to_string(value.size()) + " entries, more than " +
                 std::to_string(recovery_bounds::kArgsMax));
        }
        EventArgs args = detail::event_args_from_json(value);
        for (const auto& [name, words] : args) {
            words_bytes += name.size() + words.size();
        }
        if (words_bytes > recovery_bounds::kTextMaxBytes) {
            fail("the event's message and args are " + std::to_string(words_bytes) +
                 " bytes long, more than " + std::to_string(recovery_bounds::kTextMaxBytes));
        }
        return args;
    }

    RunEvent event(const json& object) const {
        const std::string kind = text(object, "kind");
        const auto known = event_kind_from_name(kind);
        if (!known) {
            fail("'kind' '" + kind + "' is not an event kind");
        }
        RunEvent event{time_s(object, "t_s"), *known,
                       text(object, "message", recovery_bounds::kTextMaxBytes)};
        // Files written before events kept their codes have neither: the message is the event's words.
        if (object.contains("code")) {
            event.code = text(object, "code");
        }
        if (object.contains("args")) {
            event.args = args(object, event.message.size());
        }
        return event;
    }

    RunRecoveryHeader header(const json& line) const {
        if (!line.contains("format") || line["format"] != detail::kRecoveryFormat) {
            fail("not a talus run recovery file (no \"format\": \"talus-run-recovery\")");
        }
        if (!line.contains("version") || line["version"] != 1) {
            // A version that is not a number is not dumped into the message: dump() recurses, and a deep
            // array would run it out of stack (tests/fuzz/regressions/run_recovery).
            const json* version = line.contains("version") ? &line["version"] : nullptr;
            fail("recovery file version " +
                 (version == nullptr     ? std::string("(none)")
                  : version->is_number() ? version->dump()
                                         : std::string("(not a number)")) +
                 " is not known to this program");
        }
        RunRecoveryHeader header;
        header.run_id = integer(line, "run_id", 1, std::numeric_limits<std::int64_t>::max());
        header.database = line.contains("database") ? text(line, "database", recovery_bounds::kTextMaxBytes)
                                                    : std::string();
        header.created_at = line.contains("created_at") ? text(line, "created_at") : std::string();
        header.database_id = line.contains("database_id") ? text(line, "database_id") : std::string();
        return header;
    }

    json object_line(const std::string& text) const {
        // nlohmann keeps the last of a key given twice: {"t_s": 1, "t_s": 2} would read as 2, a line
        // that says two things. Refused, as is nesting deeper than the format's (nothing is built of it).
        std::vector<std::set<std::string>> keys;
        std::optional<std::string> twice;
        bool too_deep = false;
        const json::parser_callback_t check = [&](int depth, json::parse_event_t event, json& parsed) {
            switch (event) {
                case json::parse_event_t::object_start:
                case json::parse_event_t::array_start:
                    if (depth > kDeepestValue) {
                        too_deep = true;
                        return false;
                    }
                    if (event == json::parse_event_t::object_start) {
                        keys.emplace_back();
                    }
                    return true;
                case json::parse_event_t::object_end:
                    if (!keys.empty()) {
                        keys.pop_back();
                    }
                    return true;
                case json::parse_event_t::key:
                    if (!keys.empty() && !keys.back().insert(parsed.get<std::string>()).second && !twice) {
                        twice = parsed.get<std::string>();
                    }
                    return true;
                default:
                    return true;
            }
        };
        json line = json::parse(text, check, false);
        if (line.is_discarded()) {
            fail("not valid JSON (a line cut short, or a number too large for a double)");
        }
        if (too_deep) {
            fail("nested deeper than a recovery file's lines are");
        }
        if (twice) {
            fail("the key '" + printable(*twice) + "' is given twice in one object");
        }
        if (!line.is_object()) {
            fail("not a JSON object");
        }
        return line;
    }

  private:
    /// The depth of an event's arg value; anything nested in it is deeper than the format.
    static constexpr int kDeepestValue = 3;

    static std::string shown(double value) {
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", value);
        return text;
    }

    /// A key for a message: at most 64 bytes of it.
    static std::string printable(const std::string& key) {
        return key.size() > 64 ? key.substr(0, 64) + "..." : key;
    }

    const std::string& file_;
    std::size_t number_;
};

/// One line of at most kLineMaxBytes (the line feed not counted); false at the end of the text. A longer
/// line is refused before it is read whole: a 300 MB line is never held.
bool bounded_line(std::istream& text, std::string& line, const std::string& name, std::size_t number) {
    line.clear();
    std::streambuf* buffer = text.rdbuf();
    bool any = false;
    for (;;) {
        const int c = buffer->sbumpc();
        if (c == std::char_traits<char>::eof()) {
            text.setstate(std::ios::eofbit);
            return any;
        }
        any = true;
        if (c == '\n') {
            return true;
        }
        if (line.size() == recovery_bounds::kLineMaxBytes) {
            throw StoreError(name + " line " + std::to_string(number) + ": longer than " +
                             std::to_string(recovery_bounds::kLineMaxBytes) +
                             " bytes, more than any line a run writes");
        }
        line += static_cast<char>(c);
    }
}

/// The first line's header; throws when the text is empty or its first line is not one.
RunRecoveryHeader read_header(std::istream& text, const std::string& name) {
    std::string first;
    if (!bounded_line(text, first, name, 1)) {
        throw StoreError(name + ": empty, not a talus run recovery file");
    }
    const LineReader reader(name, 1);
    return reader.header(reader.object_line(first));
}

}  // namespace

RunRecoveryHeader parse_run_recovery_header(std::istream& text, const std::string& name) {
    return read_header(text, name);
}

RunRecoveryContents parse_run_recovery(std::istream& text, const std::string& name) {
    RunRecoveryContents contents;
    contents.header = read_header(text, name);
    std::string line_text;
    for (std::size_t number = 2; bounded_line(text, line_text, name, number); ++number) {
        const LineReader reader(name, number);
        if (number > recovery_bounds::kLinesMax + 1) {
            reader.fail("more lines than a run writes (" + std::to_string(recovery_bounds::kLinesMax) + ")");
        }
        const json line = reader.object_line(line_text);
        if (line.contains("sample")) {
            contents.samples.push_back(reader.sample(line["sample"]));
        } else if (line.contains("measurement")) {
            contents.measurements.push_back(reader.measurement(line["measurement"]));
        } else if (line.contains("event")) {
            contents.events.push_back(reader.event(line["event"]));
        } else if (line.contains("outcome")) {
            const auto outcome = outcome_from_name(reader.text(line, "outcome"));
            if (!outcome) {
                reader.fail("'outcome' is not a run outcome");
            }
            contents.outcome = outcome;
            contents.ended_at = reader.text(line, "ended_at");
        } else {
            reader.fail("neither a sample, a measurement, an event nor an outcome");
        }
    }
    return contents;
}

std::string run_recovery_text(const RunRecoveryContents& contents) {
    std::string text = detail::recovery_header_line(contents.header) +
                       detail::recovery_lines(contents.samples, contents.measurements, contents.events);
    if (contents.outcome) {
        text += detail::recovery_outcome_line(*contents.outcome, contents.ended_at);
    }
    return text;
}

}  // namespace talus::sessions
