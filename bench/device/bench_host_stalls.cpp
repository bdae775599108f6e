// Host stalls against talus-devsim, protocol version 1 and version 2 side by side: a child process stops
// this process (the host) for 50 ms every 150 ms while it plays a 2 s plan (gentle dorsiflexions, 100 Hz) on
// talus-devsim's pseudo-terminal, and what the simulated actuators executed (--record, ideal drives) is
// compared with what the host commanded (tests/support/stalled_run).
//
// Counters: max_error_um (the worst leg's worst distance from the commanded motion, at the one clock offset
// that fits best), timing_error_ms (how far the best offset of any half second strays from the run's),
// host_lateness_max_ms (the stalls, as the host's ticks saw them), standstill_max_ms (the longest the
// executed motion stood still while the commanded one moved), completed (1 when the run completed), ticks
// (control ticks compared). Under version 1 the device goes to each setpoint when it arrives: with ideal
// drives its motion is a staircase at the plan's rate, so max_error_um is about a step even without stalls.
#include <QCoreApplication>
#include <benchmark/benchmark.h>

#include "support/plans.hpp"
#include "support/stalled_run.hpp"

namespace {

void BM_HostStalls(benchmark::State& state) {
    const int protocol_version = static_cast<int>(state.range(0));
    const std::chrono::milliseconds stall(state.range(1));
    talus::testing::StalledRun run;
    for (auto _ : state) {
        run = talus::testing::run_stalled_on_devsim(protocol_version, talus::testing::gentle_plan(1), stall,
                                                    std::chrono::milliseconds(150),
                                                    "bench-v" + std::to_string(protocol_version));
    }
    state.counters["max_error_um"] = run.match.max_error_m * 1e6;
    state.counters["timing_error_ms"] = run.match.max_timing_error_s * 1e3;
    state.counters["host_lateness_max_ms"] = run.outcome.progress.max_lateness_ms;
    state.counters["completed"] = run.outcome.outcome == talus::sessions::RunOutcome::kCompleted ? 1.0 : 0.0;
    state.counters["ticks"] = static_cast<double>(run.match.ticks);
    state.counters["standstill_max_ms"] = run.match.longest_standstill_s * 1e3;
}

BENCHMARK(BM_HostStalls)
    ->ArgNames({"protocol", "stall_ms"})
    ->ArgsProduct({{1, 2}, {0, 50}})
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
