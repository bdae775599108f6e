// talus-devsim: the device side of the talus line protocol (device/PROTOCOL.md) on a pseudo-terminal,
// backed by the simulated actuators, so the serial driver can be run end to end without hardware.
//
//   talus-devsim [--profile FILE] [--time-scale K] [--fault KIND[:ARG]@SECONDS]... [--link PATH]
//                [--seed N] [--status-interval S] [--trace] [--protocol 1|2|3] [--queue-depth N]
//                [--control-rate HZ] [--lag-ms MS] [--record FILE]
//
// --protocol 1 is a device without the timed queue (version 1), 2 one that cannot release an emergency stop
// in place (version 2); 3, the default, does both. --queue-depth is announced as given, so a
// host can be shown an absurd one. --record FILE writes what the actuators executed at every control tick:
// "device_time_us,l1_um,l2_um,l3_um", one line a tick. --lag-ms 0 makes the drives ideal (no lag), so the
// record shows the commanded motion itself.
//
// Prints the pty path on stdout (one line), then logs state changes and a status line on stderr. Faults
// given with --fault fire that many device seconds after the first setpoint; typed on stdin without "@..."
// ("stall:2", "silence", "garble", "delay:0.3", "drift:0.002", "disconnect") they fire at once. Besides the
// faults an honest device has, it can lie on the wire so that a human can watch the host refuse to believe
// it: "ack-ahead", "ack-stale", "flood", "skip-setpoints:2", "fault-bits-while-moving", "clock-backwards",
// "clock-jump:5", "absurd-lengths", "ignore-stop" and "mute-stop" (an emergency stop answered still moving,
// or never answered), "freeze" (no actuator moves), "offset-length:0.01", "garble-every:2"
// (docs/device-safety.md says what the host makes of each).
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "pseudo_terminal.hpp"
#include "talus/device/drivers/device_choice.hpp"
#include "talus/device/sim/simulated_device.hpp"
#include "talus/device/streaming/session_clock.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/resources/embedded_resources.hpp"

namespace {

volatile std::sig_atomic_t g_quit = 0;
void on_signal(int) {
    g_quit = 1;
}

struct Options {
    std::optional<std::string> profile;
    double time_scale = 1.0;
    std::vector<talus::device::ScheduledFault> faults;
    std::optional<std::filesystem::path> link;
    unsigned seed = 1;
    double status_interval_s = 1.0;
    bool trace = false;
    int protocol_version = 3;
    std::optional<std::int64_t> queue_depth;
    std::optional<double> control_rate_hz;
    std::optional<double> lag_ms;
    std::optional<std::filesystem::path> record;
};

std::string usage() {
    return "usage: talus-devsim [--profile FILE] [--time-scale K] [--fault KIND[:ARG]@SECONDS]... [--link "
           "PATH]\n"
           "                    [--seed N] [--status-interval S] [--trace] [--protocol 1|2|3] [--queue-depth "
           "N]\n"
           "                    [--control-rate HZ] [--lag-ms MS] [--record FILE]\n"
           "  faults: " +
           talus::device::fault_kind_usage() + "\n";
}

double parse_positive(const std::string& text, const char* what) {
    std::size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !(value > 0.0) || !std::isfinite(value)) {
        throw std::invalid_argument(std::string(what) + " '" + text + "' is not a positive number");
    }
    return value;
}

double parse_not_negative(const std::string& text, const char* what) {
    if (text == "0") {
        return 0.0;
    }
    return parse_positive(text, what);
}

std::int64_t parse_integer(const std::string& text, const char* what) {
    std::size_t used = 0;
    long long value = 0;
    try {
        value = std::stoll(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size()) {
        throw std::invalid_argument(std::string(what) + " '" + text + "' is not an integer");
    }
    return value;
}

Options parse_options(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string word = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                throw std::invalid_argument(word + " needs a value");
            }
            return argv[++i];
        };
        if (word == "--profile") {
            options.profile = value();
        } else if (word == "--time-scale") {
            options.time_scale = parse_positive(value(), "--time-scale");
        } else if (word == "--fault") {
            options.faults.push_back(talus::device::parse_scheduled_fault(value()));
        } else if (word == "--link") {
            options.link = value();
        } else if (word == "--seed") {
            options.seed = static_cast<unsigned>(parse_positive(value(), "--seed"));
        } else if (word == "--status-interval") {
            options.status_interval_s = parse_positive(value(), "--status-interval");
        } else if (word == "--trace") {
            options.trace = true;
        } else if (word == "--protocol") {
            const std::string version = value();
            if (version != "1" && version != "2" && version != "3") {
                throw std::invalid_argument("--protocol '" + version + "' is not 1, 2 or 3");
            }
            options.protocol_version = version[0] - '0';
        } else if (word == "--queue-depth") {
            options.queue_depth = parse_integer(value(), "--queue-depth");
        } else if (word == "--control-rate") {
            options.control_rate_hz = parse_positive(value(), "--control-rate");
        } else if (word == "--lag-ms") {
            options.lag_ms = parse_not_negative(value(), "--lag-ms");
        } else if (word == "--record") {
            options.record = value();
        } else {
            throw std::invalid_argument("unknown option '" + word + "'");
        }
    }
    return options;
}

talus::kinematics::DeviceProfile load_profile(const Options& options) {
    return options.profile
               ? talus::kinematics::load_device_profile(*options.profile)
               : talus::kinematics::parse_device_profile(talus::resources::default_device_profile_json());
}

void print_status(const talus::device::SimulatedDevice& device, double now_s) {
    const auto& position = device.actuators().positions_m();
    std::fprintf(stderr,
                 "[%9.3f s] %-17s faults %-12s legs %.6f %.6f %.6f m  setpoints %zu  last seq %u  replies "
                 "dropped %zu\n",
                 now_s, talus::device::state_name(device.state()).c_str(),
                 talus::device::describe_fault_bits(device.fault_bits()).c_str(), position[0], position[1],
                 position[2], device.setpoints_received(), device.last_sequence(), device.replies_dropped());
}

/// Faults typed on stdin fire at once.
void read_console(talus::device::SimulatedDevice& device, std::string& pending) {
    char buffer[256];
    const ssize_t got = ::read(STDIN_FILENO, buffer, sizeof buffer);
    if (got <= 0) {
        return;
    }
    pending.append(buffer, static_cast<std::size_t>(got));
    for (std::size_t end = pending.find('\n'); end != std::string::npos; end = pending.find('\n')) {
        std::string line = pending.substr(0, end);
        pending.erase(0, end + 1);
        if (line.empty()) {
            continue;
        }
        try {
            const auto fault = talus::device::parse_scheduled_fault(
                line.find('@') == std::string::npos ? line + "@0" : line);
            device.inject(fault.kind, fault.argument);
        } catch (const std::exception& error) {
            std::fprintf(stderr, "talus-devsim: %s\n", error.what());
        }
    }
}

bool write_all(int fd, const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (wrote < 0) {
            // No reader on the other side fills the pty: a real device's replies are lost the same way.
            return errno == EAGAIN;
        }
        done += static_cast<std::size_t>(wrote);
    }
    return true;
}

void write_record(std::ofstream& record, const std::vector<talus::device::ExecutedSample>& executed) {
    for (const talus::device::ExecutedSample& sample : executed) {
        record << sample.time_us << ',' << sample.lengths_um[0] << ',' << sample.lengths_um[1] << ','
               << sample.lengths_um[2] << '\n';
    }
}

int serve(const Options& options) {
    const talus::kinematics::Mechanism mechanism = talus::kinematics::make_mechanism(load_profile(options));
    talus::device::SimulatedDeviceConfig config =
        talus::device::simulated_device_for(mechanism, options.time_scale);
    config.actuators.seed = options.seed;
    config.protocol_version = options.protocol_version;
    if (options.queue_depth) {
        config.queue_depth = *options.queue_depth;
    }
    if (options.control_rate_hz) {
        config.control_rate_hz = *options.control_rate_hz;
    }
    if (options.lag_ms) {
        config.actuators.lag_time_constant_s = *options.lag_ms * 1e-3;
    }
    std::ofstream record;
    if (options.record) {
        record.open(*options.record, std::ios::trunc);
        if (!record) {
            throw std::runtime_error("cannot write the record file '" + options.record->string() + "'");
        }
        record << "device_time_us,l1_um,l2_um,l3_um\n";
        config.record_execution = true;
    }
    talus::devsim::PseudoTerminal pty;
    if (options.link) {
        std::filesystem::remove(*options.link);
        std::filesystem::create_symlink(pty.slave_path(), *options.link);
    }
    std::cout << (options.link ? options.link->string() : pty.slave_path()) << std::endl;

    const talus::device::SessionClock clock(options.time_scale);
    talus::device::SimulatedDevice device(config, 0.0);
    for (const auto& fault : options.faults) {
        device.schedule(fault);
    }
    std::fprintf(stderr,
                 "talus-devsim: %s on %s, protocol %d, stroke %.3f..%.3f m, speed %.3f m/s, time scale %g\n",
                 config.firmware.c_str(), pty.slave_path().c_str(), config.protocol_version,
                 config.actuators.stroke_min_m, config.actuators.stroke_max_m, config.actuators.max_speed_m_s,
                 options.time_scale);

    std::string console_pending;
    double next_status_s = 0.0;
    while (!g_quit) {
        pollfd fds[2] = {{pty.master_fd(), POLLIN, 0}, {STDIN_FILENO, POLLIN, 0}};
        ::poll(fds, 2, 1);
        const double now_s = clock.now_s();
        if (fds[0].revents & POLLIN) {
            char buffer[4096];
            const ssize_t got = ::read(pty.master_fd(), buffer, sizeof buffer);
            if (got > 0) {
                if (options.trace) {
                    std::fprintf(stderr, "<- %.*s", static_cast<int>(got), buffer);
                }
                device.receive(std::string_view(buffer, static_cast<std::size_t>(got)), now_s);
            }
        }
        if (fds[1].revents & POLLIN) {
            read_console(device, console_pending);
        }
        device.advance(now_s);
        const std::string out = device.take_output(now_s);
        if (!out.empty()) {
            if (options.trace) {
                std::fprintf(stderr, "-> %s", out.c_str());
            }
            write_all(pty.master_fd(), out);
        }
        if (record.is_open()) {
            write_record(record, device.take_executed());
        }
        for (const std::string& line : device.take_log()) {
            std::fprintf(stderr, "[%9.3f s] %s\n", now_s, line.c_str());
        }
        if (device.disconnected()) {
            std::fprintf(stderr, "[%9.3f s] disconnected: closing the pseudo-terminal\n", now_s);
            break;
        }
        if (now_s >= next_status_s) {
            print_status(device, now_s);
            next_status_s = now_s + options.status_interval_s * options.time_scale;
        }
    }
    if (record.is_open()) {
        device.advance(clock.now_s());
        write_record(record, device.take_executed());
        record.close();
    }
    pty.close();
    if (options.link) {
        std::filesystem::remove(*options.link);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::signal(SIGPIPE, SIG_IGN);
    try {
        return serve(parse_options(argc, argv));
    } catch (const std::invalid_argument& error) {
        std::fprintf(stderr, "talus-devsim: %s\n%s", error.what(), usage().c_str());
        return 2;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "talus-devsim: %s\n", error.what());
        return 2;
    }
}
