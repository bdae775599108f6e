// How fast a 30-minute plan at 100 Hz expands and validates (target: well under 100 ms), and whether the
// sample writer sustains 1 kHz logging with room to spare.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <benchmark/benchmark.h>
#include <libpq-fe.h>

#include "talus/kinematics/device_profile_json.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/resources/embedded_resources.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/plan_validation.hpp"
#include "talus/sessions/sample_writer.hpp"
#include "talus/sessions/session_store.hpp"
#include "talus/sessions/trajectory.hpp"

namespace {

using namespace talus;

kinematics::DeviceProfile profile() {
    kinematics::DeviceProfile loaded =
        kinematics::parse_device_profile(resources::default_device_profile_json());
    loaded.platform_joint_offset_deg = 20.0;  // clear of the paper layout's singular neutral pose
    return loaded;
}

/// Every movement, repeated until the plan lasts 30 minutes.
sessions::SessionPlan thirty_minute_plan() {
    sessions::SessionPlan plan =
        sessions::parse_plan(R"({"format": "talus-plan", "version": 1, "name": "30 min",
      "warm_up": {"repetitions": 2, "range_fraction": 0.5}, "exercises": [
        {"movement": "dorsiflexion", "from_deg": -15, "to_deg": 20, "speed_deg_s": 10, "repetitions": 20,
         "hold_s": 2, "rest_s": 10},
        {"movement": "eversion", "from_deg": -8, "to_deg": 15, "speed_deg_s": 8, "repetitions": 20, "hold_s": 2,
         "rest_s": 10, "profile": "cosine"},
        {"movement": "abduction", "from_deg": -8, "to_deg": 8, "speed_deg_s": 6, "repetitions": 20, "hold_s": 1,
         "rest_s": 10, "profile": "trapezoid", "accel_deg_s2": 20},
        {"movement": "circumduction", "dorsiflexion_deg": [-12, 15], "eversion_deg": [-6, 12], "speed_deg_s": 10,
         "repetitions": 10, "hold_s": 1, "rest_s": 10}]})");
    const sessions::SessionPlan block = plan;
    while (sessions::plan_duration_s(plan) < 1800.0) {
        plan.exercises.insert(plan.exercises.end(), block.exercises.begin(), block.exercises.end());
    }
    return plan;
}

void BM_ExpandAndValidateThirtyMinutePlan(benchmark::State& state) {
    const kinematics::DeviceProfile device = profile();
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(device);
    const sessions::SessionPlan plan = thirty_minute_plan();
    std::size_t samples = 0;
    for (auto _ : state) {
        const sessions::Trajectory trajectory =
            sessions::expand_plan(plan, mechanism, talus::kinematics::FootSide::kRight);
        const sessions::ValidationReport report =
            sessions::validate_trajectory(plan, trajectory, device, mechanism);
        samples = report.samples_checked;
        benchmark::DoNotOptimize(report.violations.data());
        if (!report.valid()) {
            state.SkipWithError("the benchmark plan should be valid");
        }
    }
    state.counters["samples"] = static_cast<double>(samples);
    state.counters["plan_s"] = sessions::plan_duration_s(plan);
}
BENCHMARK(BM_ExpandAndValidateThirtyMinutePlan)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_ExpandThirtyMinutePlan(benchmark::State& state) {
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile());
    const sessions::SessionPlan plan = thirty_minute_plan();
    for (auto _ : state) {
        benchmark::DoNotOptimize(
            sessions::expand_plan(plan, mechanism, talus::kinematics::FootSide::kRight).samples.data());
    }
}
BENCHMARK(BM_ExpandThirtyMinutePlan)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// Where each logging benchmark writes: range(0) 0 is an SQLite file in the temporary directory, 1 a
/// PostgreSQL server (the one of PGHOST, PGPORT, ...: run the program under `pg_virtualenv -v 15`, whose
/// server listens on localhost, so the samples go over loopback TCP), in a schema made afresh for each run.
struct BenchDatabase {
    sessions::StoreLocation location;
    std::string missing;  // why there is none (no server), else empty
};

/// Runs SQL on the server of the environment; the server's message, or "" when it ran.
std::string on_server(const std::string& sql) {
    PGconn* connection = PQconnectdb("");
    PQsetNoticeProcessor(connection, [](void*, const char*) {}, nullptr);  // "drop cascades to ..."
    std::string error = PQstatus(connection) == CONNECTION_OK ? "" : PQerrorMessage(connection);
    if (error.empty()) {
        PGresult* result = PQexec(connection, sql.c_str());
        if (PQresultStatus(result) != PGRES_COMMAND_OK) {
            error = PQresultErrorMessage(result);
        }
        PQclear(result);
    }
    PQfinish(connection);
    return error;
}

BenchDatabase bench_database(std::int64_t backend, const std::string& name) {
    if (backend == 0) {
        return {std::filesystem::temp_directory_path() /
                    ("talus-bench-" + name + "-" + std::to_string(::getpid()) + ".sqlite"),
                {}};
    }
    if (std::getenv("PGHOST") == nullptr && std::getenv("PGPORT") == nullptr) {
        return {std::filesystem::path("none"), "no PostgreSQL server: run under pg_virtualenv -v 15"};
    }
    const char* database = std::getenv("PGDATABASE");
    const std::string schema = "talus_bench_" + name;
    return {sessions::StoreLocation::postgres_uri(std::string("postgresql:///") +
                                                  (database != nullptr ? database : "postgres") +
                                                  "?options=-c%20search_path%3D" + schema),
            {}};
}

/// Empties the database: the file removed, or the server's schema dropped and made again.
void remove_database(const sessions::StoreLocation& location) {
    if (location.is_file()) {
        const std::filesystem::path& file = location.file();
        std::filesystem::remove(file);
        std::filesystem::remove(file.string() + "-wal");
        std::filesystem::remove(file.string() + "-shm");
        return;
    }
    const std::string uri = location.connection_uri();
    const std::string schema = uri.substr(uri.rfind("%3D") + 3);
    on_server("DROP SCHEMA IF EXISTS " + schema + " CASCADE; CREATE SCHEMA " + schema);
}

/// A new database with one patient and one open run of the thirty-minute plan; returns the run's id.
std::int64_t fresh_run(const sessions::StoreLocation& location) {
    remove_database(location);
    sessions::SessionStore store(location);
    sessions::NewPatient patient;
    patient.code = "BENCH";
    return store
        .begin_run({store.add_patient(patient).id, std::nullopt, sessions::plan_to_json(thirty_minute_plan()),
                    kinematics::device_profile_to_json(profile()), "bench"})
        .id;
}

/// One second of 1 kHz setpoints with feedback, pushed in real time; reports the worst push latency
/// (what the streamer waits) and how long after the last push everything is committed.
void BM_SustainedLoggingAt1kHz(benchmark::State& state) {
    const BenchDatabase database = bench_database(state.range(0), "1khz");
    if (!database.missing.empty()) {
        state.SkipWithError(database.missing.c_str());
        return;
    }
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile());
    const sessions::Trajectory trajectory =
        sessions::expand_plan(thirty_minute_plan(), mechanism, talus::kinematics::FootSide::kRight);
    double worst_push_us = 0.0;
    double drain_ms = 0.0;
    std::int64_t sequence = 0;
    for (auto _ : state) {
        sessions::SampleWriter writer(database.location, fresh_run(database.location));
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < 1000; ++i) {
            sessions::LoggedSample sample;
            sample.sequence = sequence++;
            sample.commanded = trajectory.samples[static_cast<std::size_t>(i)];
            sample.measured_lengths_m = sample.commanded.lengths_m;
            const auto before = std::chrono::steady_clock::now();
            writer.push(sample);
            const auto after = std::chrono::steady_clock::now();
            worst_push_us =
                std::max(worst_push_us, std::chrono::duration<double, std::micro>(after - before).count());
            std::this_thread::sleep_until(start + std::chrono::microseconds(1000 * (i + 1)));
        }
        const auto last_push = std::chrono::steady_clock::now();
        writer.flush();
        drain_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - last_push).count();
        if (writer.error() || writer.samples_committed() != 1000) {
            state.SkipWithError("the writer did not keep up");
        }
        sequence = 0;
    }
    remove_database(database.location);
    state.counters["worst_push_us"] = worst_push_us;
    state.counters["drain_after_last_push_ms"] = drain_ms;
}
BENCHMARK(BM_SustainedLoggingAt1kHz)
    ->ArgName("postgres")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->UseRealTime();

/// How many samples per second the writer's thread commits when pushed as fast as possible: for a server,
/// the upload throughput over loopback.
void BM_WriterThroughput(benchmark::State& state) {
    const BenchDatabase database = bench_database(state.range(0), "throughput");
    if (!database.missing.empty()) {
        state.SkipWithError(database.missing.c_str());
        return;
    }
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile());
    const sessions::Trajectory trajectory =
        sessions::expand_plan(thirty_minute_plan(), mechanism, talus::kinematics::FootSide::kRight);
    constexpr int kSamples = 20000;
    for (auto _ : state) {
        state.PauseTiming();
        sessions::SampleWriter writer(database.location, fresh_run(database.location));
        state.ResumeTiming();
        for (int i = 0; i < kSamples; ++i) {
            sessions::LoggedSample sample;
            sample.sequence = i;
            sample.commanded = trajectory.samples[static_cast<std::size_t>(i)];
            writer.push(sample);
        }
        writer.flush();
    }
    state.SetItemsProcessed(state.iterations() * kSamples);
    remove_database(database.location);
}
BENCHMARK(BM_WriterThroughput)
    ->ArgName("postgres")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
