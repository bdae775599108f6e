#include "support/stalled_run.hpp"

#include <csignal>
#include <optional>

#include "support/child_process.hpp"
#include "support/host_staller.hpp"
#include "support/profiles.hpp"
#include "support/scratch_run.hpp"
#include "talus/device/drivers/protocol_driver.hpp"
#include "talus/device/drivers/serial_link.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::testing {

StalledRun run_stalled_on_devsim(int protocol_version, const sessions::SessionPlan& plan,
                                 std::chrono::milliseconds stall, std::chrono::milliseconds interval,
                                 const std::string& name) {
    ScratchRun scratch("stalled-" + name);
    const std::filesystem::path record = scratch.directory() / "executed.csv";
    std::string pty;
    auto devsim = start_devsim({"--protocol", std::to_string(protocol_version), "--lag-ms", "0", "--record",
                                record.string(), "--status-interval", "100"},
                               scratch.directory() / "devsim.log", pty);
    const kinematics::Mechanism mechanism = default_mechanism();
    device::ProtocolDriver driver(std::make_unique<device::SerialLink>(pty), mechanism);
    device::StreamerOptions options;
    options.watchdog_bound = std::chrono::milliseconds(300);  // above the stalls: they are not faults
    StalledRun run;
    {
        device::Streamer streamer(driver,
                                  sessions::expand_plan(plan, mechanism, kinematics::FootSide::kRight),
                                  scratch.log(), options);
        std::optional<HostStaller> staller;
        if (stall.count() > 0) {
            staller.emplace(stall, interval);
        }
        streamer.start();
        run.outcome = streamer.wait();
        staller.reset();
    }
    devsim->signal(SIGTERM);
    devsim->wait();
    sessions::SessionStore& store = scratch.finish();
    const std::vector<sessions::LoggedSample> samples = store.samples(scratch.run_id());
    run.samples = samples.size();
    if (!samples.empty()) {
        run.first_sample_s = samples.front().commanded.t_s;
        run.last_sample_s = samples.back().commanded.t_s;
    }
    run.match = match_motion(read_execution_record(record), samples);
    return run;
}

}  // namespace talus::testing
