// What the console's check of the audit trail at its start costs (clinic::check_audit_witness: every entry
// read and hashed, then each kept anchor looked up), for trails of 10,000 and 100,000 entries. The trail is
// made once per length in a file on /dev/shm (its appends would otherwise wait for the disk), outside the
// timing.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "talus/clinic/audit_trail.hpp"
#include "talus/clinic/audit_witness.hpp"
#include "talus/sessions/session_store.hpp"

namespace {

using namespace talus;

std::filesystem::path scratch_folder() {
    const std::filesystem::path shm = "/dev/shm";
    const std::filesystem::path base =
        std::filesystem::exists(shm) ? shm : std::filesystem::temp_directory_path();
    return base / ("talus-audit-bench-" + std::to_string(::getpid()));
}

/// A sealed database whose trail holds `entries` entries like the console's own (a patient's record read).
std::filesystem::path trail_of(std::int64_t entries) {
    const std::filesystem::path folder = scratch_folder();
    std::filesystem::create_directories(folder);
    const std::filesystem::path file = folder / ("trail-" + std::to_string(entries) + ".sqlite");
    if (std::filesystem::exists(file)) {
        return file;
    }
    sessions::SessionStore store(file);
    clinic::seal_audit_trail(store);
    for (std::int64_t i = 0; i < entries; ++i) {
        store.record_audit(
            {"patient_read", "LIM-" + std::to_string(i % 500), "record shown on the patients screen"});
    }
    return file;
}

void BM_CheckAuditTrailAtStart(benchmark::State& state) {
    const std::filesystem::path file = trail_of(state.range(0));
    sessions::SessionStore store(file);
    clinic::seal_audit_trail(store);
    clinic::AuditWitness witness(scratch_folder() / "witness", file);
    clinic::keep_audit_end(store, witness);
    for (auto _ : state) {
        const clinic::WitnessCheck check = clinic::check_audit_witness(store, witness);
        if (!check.intact()) {
            state.SkipWithError(check.verdict.reason.c_str());
            break;
        }
        benchmark::DoNotOptimize(check.verdict.entries);
    }
    state.counters["entries"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_CheckAuditTrailAtStart)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    std::filesystem::remove_all(scratch_folder());
    return 0;
}
