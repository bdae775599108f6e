#include "talus/sessions/run_recovery_contents.hpp"

#include <cmath>
#include <limits>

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

    /// A finite number: a time or a length of infinity (1e999 in the file) is not one the run logged.
    double number(const json& object, const char* name) const {
        const json& value = field(object, name);
        if (!value.is_number()) {
            fail(std::string("'") + name + "' is not a number");
        }
        const double number = value.get<double>();
        if (!std::isfinite(number)) {
            fail(std::string("'") + name + "' is not a finite number");
        }
        return number;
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
        return integer(object, "sequence", 0, std::numeric_limits<std::int64_t>::max());
    }

    int small_integer(const json& object, const char* name, int lowest) const {
        return static_cast<int>(integer(object, name, lowest, std::numeric_limits<int>::max()));
    }

    std::string text(const json& object, const char* name) const {
        const json& value = field(object, name);
        if (!value.is_string()) {
            fail(std::string("'") + name + "' is not text");
        }
        return value.get<std::string>();
    }

    Eigen::Vector3d vector(const json& object, const char* name) const {
        const json& value = field(object, name);
        if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
            !value[2].is_number()) {
            fail(std::string("'") + name + "' is not three numbers");
        }
        const Eigen::Vector3d vector(value[0].get<double>(), value[1].get<double>(), value[2].get<double>());
        if (!vector.allFinite()) {
            fail(std::string("'") + name + "' is not three finite numbers");
        }
        return vector;
    }

    std::optional<DeviceReport> device(const json& object) const {
        if (!object.contains("device")) {
            return std::nullopt;
        }
        const json& report = object.at("device");
        return DeviceReport{number(report, "time_s"), text(report, "state"),
                            static_cast<std::uint32_t>(
                                integer(report, "fault_bits", 0, std::numeric_limits<std::uint32_t>::max()))};
    }

    LoggedSample sample(const json& object) const {
        LoggedSample sample;
        sample.sequence = sequence(object);
        TrajectorySample& c = sample.commanded;
        c.t_s = number(object, "t_s");
        c.exercise_index = small_integer(object, "exercise", 0);
        c.repetition = small_integer(object, "repetition", -1);
        c.phase = static_cast<SamplePhase>(integer(object, "phase", 0, static_cast<int>(SamplePhase::kRest)));
        c.angles_rad = vector(object, "angles_rad");
        c.angular_velocity_rad_s = vector(object, "angular_velocity_rad_s");
        c.lengths_m = vector(object, "lengths_m");
        c.leg_speeds_m_s = vector(object, "leg_speeds_m_s");
        if (object.contains("measured_lengths_m")) {
            sample.measured_lengths_m = vector(object, "measured_lengths_m");
        }
        if (object.contains("measured_angles_rad")) {
            sample.measured_angles_rad = vector(object, "measured_angles_rad");
        }
        sample.device = device(object);
        return sample;
    }

    Measurement measurement(const json& object) const {
        Measurement measurement;
        measurement.sequence = sequence(object);
        measurement.lengths_m = vector(object, "lengths_m");
        if (object.contains("angles_rad")) {
            measurement.angles_rad = vector(object, "angles_rad");
        }
        measurement.device = device(object);
        return measurement;
    }

    RunEvent event(const json& object) const {
        const std::string kind = text(object, "kind");
        const auto known = event_kind_from_name(kind);
        if (!known) {
            fail("'kind' '" + kind + "' is not an event kind");
        }
        RunEvent event{number(object, "t_s"), *known, text(object, "message")};
        // Files written before events kept their codes have neither: the message is the event's words.
        if (object.contains("code")) {
            event.code = text(object, "code");
        }
        if (object.contains("args")) {
            event.args = detail::event_args_from_json(object["args"]);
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
        header.database = line.contains("database") ? text(line, "database") : std::string();
        header.created_at = line.contains("created_at") ? text(line, "created_at") : std::string();
        return header;
    }

    json object_line(const std::string& text) const {
        json line = json::parse(text, nullptr, false);
        if (line.is_discarded()) {
            fail("not valid JSON (a line cut short, or a number too large for a double)");
        }
        if (!line.is_object()) {
            fail("not a JSON object");
        }
        return line;
    }

  private:
    const std::string& file_;
    std::size_t number_;
};

/// The first line's header; throws when the text is empty or its first line is not one.
RunRecoveryHeader read_header(std::istream& text, const std::string& name) {
    std::string first;
    if (!std::getline(text, first)) {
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
    for (std::size_t number = 2; std::getline(text, line_text); ++number) {
        const LineReader reader(name, number);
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
