// Pacing jitter of the streamer: the interval between consecutive setpoints as they are written to the link,
// against the plan's period, at 100, 200 and 500 Hz, with the machine idle and with a busy thread on the
// other core, sleeping to each deadline (spin_margin_us 0) and with the default 200 us spin before it, side
// by side. The whole streamer runs (feedback, limiter, logging to SQLite), on the in-process simulated
// device in real time, so the figures are what a patient's platform would see from this process.
//
// Counters (microseconds of |interval - period|): jitter_median_us, jitter_p99_us, jitter_max_us, and
// p99_percent_of_period. Each benchmark plays one ~5 s plan once.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <thread>
#include <vector>

#include <QCoreApplication>
#include <benchmark/benchmark.h>

#include "talus/clinic/store_run_log.hpp"
#include "talus/device/drivers/device_choice.hpp"
#include "talus/device/drivers/loopback_link.hpp"
#include "talus/device/drivers/protocol_driver.hpp"
#include "talus/device/streaming/streamer.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/resources/embedded_resources.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/run_recorder.hpp"
#include "talus/sessions/session_store.hpp"

namespace {

using Clock = std::chrono::steady_clock;

/// Notes when each setpoint frame leaves.
class TimestampingLink : public talus::device::Link {
  public:
    TimestampingLink(std::unique_ptr<talus::device::Link> inner, std::vector<Clock::time_point>& stamps)
        : inner_(std::move(inner)), stamps_(stamps) {}
    void open() override { inner_->open(); }
    void close() override { inner_->close(); }
    bool is_open() const override { return inner_->is_open(); }
    void write(std::string_view bytes) override {
        if (bytes.starts_with("$S") || bytes.starts_with("$T")) {  // version 1 or 2
            stamps_.push_back(Clock::now());
        }
        inner_->write(bytes);
    }
    std::string read_available() override { return inner_->read_available(); }
    std::string read_waiting(int timeout_ms) override { return inner_->read_waiting(timeout_ms); }
    std::string name() const override { return inner_->name(); }

  private:
    std::unique_ptr<talus::device::Link> inner_;
    std::vector<Clock::time_point>& stamps_;
};

talus::sessions::SessionPlan plan_at(double rate_hz) {
    talus::sessions::SessionPlan plan;
    plan.name = "pacing";
    plan.rate_hz = rate_hz;
    plan.transition_speed_deg_s = 20.0;
    plan.exercises.push_back({.movement = talus::sessions::Movement::kDorsiflexion,
                              .from_deg = -10.0,
                              .to_deg = 15.0,
                              .speed_deg_s = 20.0,
                              .repetitions = 2,
                              .hold_s = 0.2});
    return plan;
}

/// A thread that keeps one core busy until destroyed.
class BusyCore {
  public:
    BusyCore()
        : thread_([this] {
              volatile std::uint64_t spin = 0;
              while (!stop_.load(std::memory_order_relaxed)) {
                  spin = spin + 1;
              }
          }) {}
    ~BusyCore() {
        stop_ = true;
        thread_.join();
    }

  private:
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

double percentile(std::vector<double> values, double fraction) {
    std::sort(values.begin(), values.end());
    const std::size_t index =
        std::min(values.size() - 1, static_cast<std::size_t>(fraction * (values.size() - 1) + 0.5));
    return values[index];
}

void BM_SetpointPacing(benchmark::State& state) {
    const double rate_hz = static_cast<double>(state.range(0));
    const bool loaded = state.range(1) != 0;
    const auto spin_margin_us = state.range(2);
    const auto profile =
        talus::kinematics::parse_device_profile(talus::resources::default_device_profile_json());
    const auto mechanism = talus::kinematics::make_mechanism(profile);
    const auto trajectory =
        talus::sessions::expand_plan(plan_at(rate_hz), mechanism, talus::kinematics::FootSide::kRight);
    const std::filesystem::path directory =
        std::filesystem::temp_directory_path() / ("talus-bench-pacing-" + std::to_string(::getpid()));
    std::filesystem::create_directories(directory);
    const std::filesystem::path database = directory / "bench.sqlite";

    std::vector<double> jitter_us;
    talus::device::StreamProgress last_progress;
    for (auto _ : state) {
        std::filesystem::remove(database);
        talus::sessions::SessionStore store(database);
        talus::sessions::NewPatient patient;
        patient.code = "BENCH";
        talus::sessions::NewRun new_run;
        new_run.patient_id = store.add_patient(patient).id;
        new_run.plan_json = talus::sessions::plan_to_json(plan_at(rate_hz));
        new_run.profile_json = talus::kinematics::device_profile_to_json(profile);
        new_run.device = "sim";
        talus::sessions::RunRecorder recorder(store, new_run);
        std::vector<Clock::time_point> stamps;
        stamps.reserve(trajectory.samples.size() + 2000);
        talus::device::ProtocolDriver driver(
            std::make_unique<TimestampingLink>(
                std::make_unique<talus::device::LoopbackLink>(talus::device::simulated_device_for(mechanism)),
                stamps),
            mechanism);
        std::optional<BusyCore> busy;
        if (loaded) {
            busy.emplace();
        }
        talus::device::StreamerOptions options;
        options.spin_margin = std::chrono::microseconds(spin_margin_us);
        talus::clinic::StoreRunLog log(recorder.writer());
        talus::device::Streamer streamer(driver, trajectory, log, options);
        streamer.start();
        const auto outcome = streamer.wait();
        busy.reset();
        recorder.finish(outcome.outcome);
        if (outcome.outcome != talus::sessions::RunOutcome::kCompleted) {
            state.SkipWithError(("run did not complete: " + outcome.reason).c_str());
            break;
        }
        last_progress = outcome.progress;
        const double period_us = 1e6 / rate_hz;
        for (std::size_t i = 1; i < stamps.size(); ++i) {
            const double interval_us =
                std::chrono::duration<double, std::micro>(stamps[i] - stamps[i - 1]).count();
            jitter_us.push_back(std::abs(interval_us - period_us));
        }
    }
    std::filesystem::remove_all(directory);
    if (jitter_us.empty()) {
        return;
    }
    const double p99 = percentile(jitter_us, 0.99);
    state.counters["jitter_median_us"] = percentile(jitter_us, 0.5);
    state.counters["jitter_p99_us"] = p99;
    state.counters["jitter_max_us"] = *std::max_element(jitter_us.begin(), jitter_us.end());
    state.counters["p99_percent_of_period"] = 100.0 * p99 / (1e6 / rate_hz);
    state.counters["intervals"] = static_cast<double>(jitter_us.size());
    // How late the thread woke at worst, and how many ticks it missed: the wake-up part of the jitter.
    state.counters["wake_lateness_max_us"] = 1000.0 * last_progress.max_lateness_ms;
    state.counters["ticks_skipped"] = static_cast<double>(last_progress.ticks_skipped);
}

BENCHMARK(BM_SetpointPacing)
    ->ArgNames({"rate_hz", "other_core_loaded", "spin_margin_us"})
    ->ArgsProduct({{100, 200, 500}, {0, 1}, {0, 200}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication application(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
