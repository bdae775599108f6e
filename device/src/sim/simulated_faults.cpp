#include "talus/device/sim/simulated_faults.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace talus::device {

namespace {

double parse_double(std::string_view text, std::string_view what, std::string_view whole) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
        throw std::invalid_argument("fault '" + std::string(whole) + "': " + std::string(what) + " '" +
                                    std::string(text) + "' is not a number");
    }
    return value;
}

struct KindSpec {
    std::string_view name;
    SimulatedFaultKind kind;
    std::string_view argument;  // what the argument is, empty when the kind takes none
};

constexpr KindSpec kKinds[] = {
    {"stall", SimulatedFaultKind::kStall, "ACTUATOR"},
    {"silence", SimulatedFaultKind::kSilence, ""},
    {"garble", SimulatedFaultKind::kGarble, ""},
    {"drift", SimulatedFaultKind::kDrift, "M_PER_S"},
    {"delay", SimulatedFaultKind::kDelay, "SECONDS"},
    {"disconnect", SimulatedFaultKind::kDisconnect, ""},
    {"ack-ahead", SimulatedFaultKind::kAckAhead, ""},
    {"ack-stale", SimulatedFaultKind::kAckStale, ""},
    {"flood", SimulatedFaultKind::kFlood, ""},
    {"skip-setpoints", SimulatedFaultKind::kSkipSetpoints, "EVERY"},
    {"fault-bits-while-moving", SimulatedFaultKind::kFaultBitsWhileMoving, ""},
    {"clock-backwards", SimulatedFaultKind::kClockBackwards, ""},
    {"clock-jump", SimulatedFaultKind::kClockJump, "SECONDS"},
    {"absurd-lengths", SimulatedFaultKind::kAbsurdLengths, ""},
    {"ignore-stop", SimulatedFaultKind::kIgnoreStop, ""},
    {"mute-stop", SimulatedFaultKind::kMuteStop, ""},
    {"freeze", SimulatedFaultKind::kFreeze, ""},
    {"offset-length", SimulatedFaultKind::kOffsetLength, "METRES"},
    {"garble-every", SimulatedFaultKind::kGarbleEvery, "EVERY"},
};

}  // namespace

std::string fault_kind_name(SimulatedFaultKind kind) {
    for (const KindSpec& spec : kKinds) {
        if (spec.kind == kind) {
            return std::string(spec.name);
        }
    }
    return "unknown";
}

std::string fault_kind_usage() {
    std::string usage;
    for (const KindSpec& spec : kKinds) {
        usage += usage.empty() ? "" : ", ";
        usage += std::string(spec.name) + (spec.argument.empty() ? "" : ":" + std::string(spec.argument));
    }
    return usage;
}

ScheduledFault parse_scheduled_fault(std::string_view text) {
    const std::size_t at = text.find('@');
    if (at == std::string_view::npos) {
        throw std::invalid_argument("fault '" + std::string(text) +
                                    "' has no '@SECONDS' (e.g. stall:2@1.5, silence@3, delay:0.3@2)");
    }
    const std::string_view head = text.substr(0, at);
    const std::size_t colon = head.find(':');
    const std::string_view name = head.substr(0, colon);
    ScheduledFault fault;
    fault.at_s = parse_double(text.substr(at + 1), "time", text);
    if (fault.at_s < 0.0) {
        throw std::invalid_argument("fault '" + std::string(text) + "': the time must not be negative");
    }
    for (const KindSpec& spec : kKinds) {
        if (spec.name != name) {
            continue;
        }
        fault.kind = spec.kind;
        const bool needs_argument = !spec.argument.empty();
        if (needs_argument != (colon != std::string_view::npos)) {
            throw std::invalid_argument("fault '" + std::string(text) + "': " + std::string(name) +
                                        (needs_argument ? " needs an argument (" + std::string(name) + ":" +
                                                              std::string(spec.argument) + "@SECONDS)"
                                                        : std::string(" takes no argument")));
        }
        if (needs_argument) {
            fault.argument = parse_double(head.substr(colon + 1), "argument", text);
        }
        if (fault.kind == SimulatedFaultKind::kStall &&
            (fault.argument != 1 && fault.argument != 2 && fault.argument != 3)) {
            throw std::invalid_argument("fault '" + std::string(text) + "': the actuator must be 1, 2 or 3");
        }
        if (fault.kind == SimulatedFaultKind::kDelay && fault.argument <= 0.0) {
            throw std::invalid_argument("fault '" + std::string(text) + "': the delay must be positive");
        }
        if (fault.kind == SimulatedFaultKind::kGarbleEvery &&
            (fault.argument < 1.0 || fault.argument != std::floor(fault.argument))) {
            throw std::invalid_argument("fault '" + std::string(text) +
                                        "': EVERY must be a whole number, 1 or more (1 corrupts every line)");
        }
        if (fault.kind == SimulatedFaultKind::kSkipSetpoints &&
            (fault.argument < 1.0 || fault.argument != std::floor(fault.argument))) {
            throw std::invalid_argument(
                "fault '" + std::string(text) +
                "': EVERY must be a whole number, 1 or more (1 skips every setpoint)");
        }
        if (fault.kind == SimulatedFaultKind::kClockJump && fault.argument <= 0.0) {
            throw std::invalid_argument("fault '" + std::string(text) + "': the jump must be positive");
        }
        return fault;
    }
    throw std::invalid_argument("fault '" + std::string(text) + "': unknown kind (" + fault_kind_usage() +
                                ")");
}

}  // namespace talus::device
