# The console's QtTest suites, in one program (linking VTK once is what takes the time). Registered twice:
# headless with no X display at all (the 3D view must show its placeholder), and under Xvfb (it must render).
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
set(CMAKE_AUTOMOC ON)
add_executable(talus_ui_tests
  ui_test_main.cpp
  ui_test_support.cpp
  platform_view_test.cpp
  pose_playback_test.cpp
  workspace_screen_test.cpp
  settings_screen_test.cpp
  main_window_test.cpp
  translations_test.cpp
)
target_link_libraries(talus_ui_tests PRIVATE talus_ui Qt6::Test)
# The clinical screens' suites: patients, composer, run, replay.
target_sources(talus_ui_tests PRIVATE
  clinic_fixture.cpp
  patients_screen_test.cpp
  composer_screen_test.cpp
  run_screen_test.cpp
  replay_screen_test.cpp
  live_language_test.cpp
  window_size_test.cpp
)
target_compile_definitions(talus_ui_tests PRIVATE
  TALUS_SPANISH_TS="${PROJECT_SOURCE_DIR}/resources/translations/talus_es.ts")

add_test(NAME ui_headless_no_display
  COMMAND env -u DISPLAY -u WAYLAND_DISPLAY QT_QPA_PLATFORM=offscreen TALUS_EXPECT_3D=0
          $<TARGET_FILE:talus_ui_tests>)
add_test(NAME ui_xvfb_renders_3d
  COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" env TALUS_EXPECT_3D=1 $<TARGET_FILE:talus_ui_tests>)
set_tests_properties(ui_headless_no_display ui_xvfb_renders_3d PROPERTIES TIMEOUT 600 LABELS ui)
