// What an edit of a 30-minute plan costs in the composer, split by thread:
//   BM_CheckThirtyMinutePlan: expansion and validation of every sample, on a worker thread (PlanChecker);
//   BM_ShowCheckOnUiThread: what the UI thread then does with the result (timeline, the leg-length plot
//     thinned to 2000 points per leg, the 3D playback's samples), the only part that can freeze the window.
// (That an edit itself returns to the event loop at once is checked by the composer's UI suite.)
// Run headless: QT_QPA_PLATFORM=offscreen build-screens/bench/ui/talus_composer_bench
#include <QApplication>
#include <benchmark/benchmark.h>

#include "charts/leg_length_chart.hpp"
#include "composer/plan_checker.hpp"
#include "composer/session_timeline.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/resources/embedded_resources.hpp"
#include "view3d/pose_playback.hpp"

namespace {

// 450 repetitions of a 4-second dorsiflexion, with a hold and three other exercises: 30 minutes at 100 Hz.
talus::sessions::SessionPlan thirty_minute_plan() {
    talus::sessions::SessionPlan plan;
    plan.name = "Thirty minutes";
    const std::array movements{talus::sessions::Movement::kDorsiflexion, talus::sessions::Movement::kEversion,
                               talus::sessions::Movement::kAbduction,
                               talus::sessions::Movement::kDorsiflexion};
    for (const auto movement : movements) {
        plan.exercises.push_back({.movement = movement,
                                  .from_deg = -5.0,
                                  .to_deg = 5.0,
                                  .speed_deg_s = 10.0,
                                  .repetitions = 90,
                                  .hold_s = 0.5});
    }
    return plan;
}

talus::kinematics::DeviceProfile profile() {
    return talus::kinematics::parse_device_profile(talus::resources::default_device_profile_json());
}

void BM_CheckThirtyMinutePlan(benchmark::State& state) {
    const auto plan = thirty_minute_plan();
    const auto device = profile();
    double duration_s = 0.0;
    for (auto _ : state) {
        const talus::ui::PlanCheck check =
            talus::ui::PlanChecker::check_now(plan, device, talus::kinematics::FootSide::kRight, {});
        duration_s = check.duration_s;
        benchmark::DoNotOptimize(check.report.violations.size());
    }
    state.counters["plan_minutes"] = duration_s / 60.0;
}
BENCHMARK(BM_CheckThirtyMinutePlan)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ShowCheckOnUiThread(benchmark::State& state) {
    const talus::ui::PlanCheck check = talus::ui::PlanChecker::check_now(
        thirty_minute_plan(), profile(), talus::kinematics::FootSide::kRight, {});
    talus::ui::LegLengthChart chart;
    chart.resize(640, 300);
    talus::ui::SessionTimeline timeline;
    talus::ui::PosePlayback playback;
    QVector<talus::ui::TimelineExercise> exercises;
    for (const auto& span : check.exercise_spans) {
        exercises.append({QStringLiteral("exercise"), span.start_s, span.end_s});
    }
    for (auto _ : state) {
        timeline.set_session(check.duration_s, exercises, {});
        chart.set_commanded(check.time_s, check.lengths_m);
        playback.set_samples(check.poses);
        QApplication::processEvents();
    }
    state.counters["samples"] = static_cast<double>(check.time_s.size());
}
BENCHMARK(BM_ShowCheckOnUiThread)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
