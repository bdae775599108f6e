// How long one frame of playback takes at 1280x800 (a protocol template's trajectory, stepped at 60 Hz of
// session time per frame), and how long the console takes from nothing to a painted window.
//   BM_PlaybackFrame_Window: the whole main window at 1280x800 on the 3D view screen; per frame the playback
//     moves on, the hand controls follow, the pose is checked, the scene moves, VTK renders offscreen, the
//     pixels are read back and the window repaints.
//   BM_PlaybackFrame_FullSize3D: the same with the 3D picture itself 1280x800 (the worst case: a maximised
//     3D area).
//   BM_StartupToFirstPaint: MainWindow constructed, shown and painted once.
#include <QApplication>
#include <QStandardPaths>
#include <QTabWidget>
#include <benchmark/benchmark.h>

#include "settings/profile_source.hpp"
#include "shell/main_window.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/trajectory.hpp"
#include "view3d/display_probe.hpp"
#include "view3d/offscreen_vtk_widget.hpp"
#include "view3d/platform_view.hpp"
#include "view3d/pose_playback.hpp"
#include "view3d/view_screen.hpp"

namespace {

using talus::ui::ConsoleSettings;

ConsoleSettings bench_settings() {
    return {QStringLiteral("/tmp/talus_ui_bench.sqlite"), talus::ui::kBuiltinDefaultProfile,
            QStringLiteral("en")};
}

std::vector<talus::ui::TimedPose> template_trajectory(const talus::kinematics::DeviceProfile& profile) {
    const auto plan =
        talus::sessions::load_plan(TALUS_RESOURCE_DIR "/protocols/lateral-sprain-2-mobility.json");
    return talus::ui::timed_poses(talus::sessions::expand_plan(
        plan, talus::kinematics::make_mechanism(profile), talus::kinematics::FootSide::kRight));
}

void play_frames(benchmark::State& state, QWidget& painted, talus::ui::ViewScreen& view) {
    auto* playback = view.playback();
    playback->seek(0.0);
    for (auto _ : state) {
        playback->advance(1.0 / 60.0);
        if (playback->position_s() >= playback->duration_s()) {
            playback->seek(0.0);
        }
        painted.repaint();  // synchronous: the VTK render and read-back happen inside this paint
    }
    state.counters["fps"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PlaybackFrame_Window(benchmark::State& state) {
    const auto profile = talus::ui::load_profile(talus::ui::kBuiltinDefaultProfile);
    talus::ui::MainWindow window(bench_settings(), profile);
    window.resize(1280, 800);
    window.show();
    window.screens()->setCurrentWidget(window.view_screen());
    window.view_screen()->set_trajectory(template_trajectory(profile), QStringLiteral("bench"));
    QApplication::processEvents();
    play_frames(state, window, *window.view_screen());
}
BENCHMARK(BM_PlaybackFrame_Window)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

void BM_PlaybackFrame_FullSize3D(benchmark::State& state) {
    const auto profile = talus::ui::load_profile(talus::ui::kBuiltinDefaultProfile);
    talus::ui::ViewScreen screen;
    screen.set_mechanism(talus::kinematics::make_mechanism(profile));
    screen.set_trajectory(template_trajectory(profile), QStringLiteral("bench"));
    screen.show();
    // Grow the screen until the 3D picture itself is 1280x800.
    auto* picture = screen.findChild<talus::ui::OffscreenVtkWidget*>();
    screen.resize(1280 + 400, 800 + 200);
    for (int attempt = 0; attempt < 3; ++attempt) {
        QApplication::processEvents();
        screen.resize(screen.size() + (QSize(1280, 800) - picture->size()));
    }
    QApplication::processEvents();
    const QImage frame = screen.view()->render_frame();
    state.counters["width"] = frame.width();
    state.counters["height"] = frame.height();
    play_frames(state, screen, screen);
}
BENCHMARK(BM_PlaybackFrame_FullSize3D)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

void BM_StartupToFirstPaint(benchmark::State& state) {
    const auto profile = talus::ui::load_profile(talus::ui::kBuiltinDefaultProfile);
    for (auto _ : state) {
        talus::ui::MainWindow window(bench_settings(), profile);
        window.resize(1280, 800);
        window.show();
        window.repaint();
        QApplication::processEvents();
    }
}
BENCHMARK(BM_StartupToFirstPaint)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace

int main(int argc, char** argv) {
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    if (!talus::ui::x_display_available()) {
        std::fprintf(stderr, "talus_ui_bench measures VTK rendering: run it under X or xvfb-run\n");
        return 2;
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
