#include "talus/sessions/run_recovery.hpp"

#include <fstream>

#include <nlohmann/json.hpp>

#include "event_args_json.hpp"
#include "run_recovery_file.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

using nlohmann::json;

/// Reads one recovery line's fields; any nlohmann error is turned into the file's and line's name.
class LineReader {
  public:
    LineReader(const std::filesystem::path& file, std::size_t number) : file_(file), number_(number) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw StoreError(file_.string() + " line " + std::to_string(number_) + ": " + what);
    }

    const json& field(const json& object, const char* name) const {
        if (!object.is_object() || !object.contains(name)) {
            fail(std::string("'") + name + "' is missing");
        }
        return object.at(name);
    }

    double number(const json& object, const char* name) const {
        const json& value = field(object, name);
        if (!value.is_number()) {
            fail(std::string("'") + name + "' is not a number");
        }
        return value.get<double>();
    }

    std::int64_t integer(const json& object, const char* name) const {
        const json& value = field(object, name);
        if (!value.is_number_integer()) {
            fail(std::string("'") + name + "' is not a whole number");
        }
        return value.get<std::int64_t>();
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
        return {value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
    }

    std::optional<DeviceReport> device(const json& object) const {
        if (!object.contains("device")) {
            return std::nullopt;
        }
        const json& report = object.at("device");
        return DeviceReport{number(report, "time_s"), text(report, "state"),
                            static_cast<std::uint32_t>(integer(report, "fault_bits"))};
    }

    LoggedSample sample(const json& object) const {
        LoggedSample sample;
        sample.sequence = integer(object, "sequence");
        TrajectorySample& c = sample.commanded;
        c.t_s = number(object, "t_s");
        c.exercise_index = static_cast<int>(integer(object, "exercise"));
        c.repetition = static_cast<int>(integer(object, "repetition"));
        const std::int64_t phase = integer(object, "phase");
        if (phase < 0 || phase > static_cast<int>(SamplePhase::kRest)) {
            fail("'phase' " + std::to_string(phase) + " is not a sample phase");
        }
        c.phase = static_cast<SamplePhase>(phase);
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
        measurement.sequence = integer(object, "sequence");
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

  private:
    const std::filesystem::path& file_;
    std::size_t number_;
};

}  // namespace

RecoveredRows import_run_recovery(SessionStore& store, const std::filesystem::path& file) {
    std::ifstream stream(file);
    if (!stream) {
        throw StoreError(file.string() + ": cannot be read");
    }
    RecoveredRows recovered;
    std::vector<LoggedSample> samples;
    std::vector<Measurement> measurements;
    std::vector<RunEvent> events;
    std::optional<std::string> ended_at;
    std::string text;
    std::size_t number = 0;
    while (std::getline(stream, text)) {
        ++number;
        const LineReader reader(file, number);
        const json line = json::parse(text, nullptr, false);
        if (line.is_discarded() || !line.is_object()) {
            reader.fail("not a JSON object");
        }
        if (number == 1) {
            if (!line.contains("format") || line["format"] != detail::kRecoveryFormat) {
                reader.fail("not a talus run recovery file (no \"format\": \"talus-run-recovery\")");
            }
            if (reader.integer(line, "version") != 1) {
                reader.fail("recovery file version " + line["version"].dump() +
                            " is not known to this program");
            }
            recovered.run_id = reader.integer(line, "run_id");
        } else if (line.contains("sample")) {
            samples.push_back(reader.sample(line["sample"]));
        } else if (line.contains("measurement")) {
            measurements.push_back(reader.measurement(line["measurement"]));
        } else if (line.contains("event")) {
            events.push_back(reader.event(line["event"]));
        } else if (line.contains("outcome")) {
            const auto outcome = outcome_from_name(reader.text(line, "outcome"));
            if (!outcome) {
                reader.fail("'outcome' is not a run outcome");
            }
            recovered.outcome = outcome;
            ended_at = reader.text(line, "ended_at");
        } else {
            reader.fail("neither a sample, a measurement, an event nor an outcome");
        }
    }
    if (number == 0) {
        throw StoreError(file.string() + ": empty, not a talus run recovery file");
    }
    const std::optional<RunRecord> run = store.run(recovered.run_id);
    if (!run) {
        throw StoreError(file.string() + ": its run " + std::to_string(recovered.run_id) + " is not in " +
                         store.file().string() + " (is this the database it came from?)");
    }
    try {
        store.append(recovered.run_id, samples, measurements, events);
    } catch (const StoreError& error) {
        throw StoreError(file.string() + ": nothing was imported: " + error.what() +
                         (std::string(error.what()).find("UNIQUE") != std::string::npos
                              ? " (some of its samples are in the run already: imported before?)"
                              : ""));
    }
    recovered.samples = static_cast<std::int64_t>(samples.size());
    recovered.measurements = static_cast<std::int64_t>(measurements.size());
    recovered.events = static_cast<std::int64_t>(events.size());
    if (recovered.outcome && !run->outcome) {
        store.finish_run(recovered.run_id, *recovered.outcome, ended_at);
    } else {
        recovered.outcome.reset();
    }
    return recovered;
}

}  // namespace talus::sessions
