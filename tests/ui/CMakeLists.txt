# The console's QtTest suites, one folder per ui/ folder, in one program (linking VTK once is what takes the
# time). `talus_ui_tests --suite FOLDER` runs that folder's suites; every folder is registered twice with
# ctest: headless with no X display at all (the 3D view must show its placeholder), and under Xvfb (it must
# render). `ctest -R composer` runs the composer's suite in both modes, `ctest -L ui_headless` every suite
# headless.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
set(CMAKE_AUTOMOC ON)
add_executable(talus_ui_tests
  support/ui_test_main.cpp
  support/ui_test_support.cpp
  support/clinic_fixture.cpp
  support/console_settings_in.cpp
  common/translations_test.cpp
  common/event_wording_test.cpp
  view3d/platform_view_test.cpp
  view3d/pose_playback_test.cpp
  view3d/ankle_axis_view_test.cpp
  patients/patients_screen_test.cpp
  patients/patient_ankle_axis_form_test.cpp
  composer/composer_screen_test.cpp
  composer/session_margins_test.cpp
  run/run_screen_test.cpp
  run/pain_and_checklist_test.cpp
  run/jog_panel_test.cpp
  run/unconfirmed_halt_test.cpp
  patients/pain_and_outcomes_test.cpp
  replay/replay_screen_test.cpp
  workspace/workspace_screen_test.cpp
  workspace/workspace_forces_test.cpp
  settings/settings_screen_test.cpp
  settings/accounts_and_run_logs_test.cpp
  shell/main_window_test.cpp
  shell/window_size_test.cpp
  shell/live_language_test.cpp
  shell/keyboard_test.cpp
  shell/console_safety_test.cpp
  login/login_test.cpp
)
target_include_directories(talus_ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(talus_ui_tests PRIVATE talus_ui talus_test_support Qt6::Test SQLite::SQLite3)
target_compile_definitions(talus_ui_tests PRIVATE
  TALUS_SPANISH_TS="${PROJECT_SOURCE_DIR}/resources/translations/talus_es.ts"
  TALUS_ENGLISH_TS="${PROJECT_SOURCE_DIR}/resources/translations/talus_en.ts"
  TALUS_DEVSIM_PATH="$<TARGET_FILE:talus-devsim>")
add_dependencies(talus_ui_tests talus-devsim)

set(TALUS_UI_SUITES common view3d patients composer run replay workspace settings shell login)
foreach(suite IN LISTS TALUS_UI_SUITES)
  add_test(NAME ui_${suite}_headless_no_display
    COMMAND env -u DISPLAY -u WAYLAND_DISPLAY QT_QPA_PLATFORM=offscreen TALUS_EXPECT_3D=0
            $<TARGET_FILE:talus_ui_tests> --suite ${suite})
  add_test(NAME ui_${suite}_xvfb_renders_3d
    COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" env TALUS_EXPECT_3D=1
            $<TARGET_FILE:talus_ui_tests> --suite ${suite})
  set_tests_properties(ui_${suite}_headless_no_display PROPERTIES LABELS "ui;ui_headless")
  set_tests_properties(ui_${suite}_xvfb_renders_3d PROPERTIES LABELS "ui;ui_xvfb")
  # Runs on the simulated device are time-scaled against a 100 ms watchdog: one suite at a time.
  set_tests_properties(ui_${suite}_headless_no_display ui_${suite}_xvfb_renders_3d
                       PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endforeach()

# A folder's private headers are its own: nothing outside it but its tests includes them.
get_property(TALUS_UI_PRIVATE_HEADERS GLOBAL PROPERTY TALUS_UI_PRIVATE_HEADERS)
add_test(NAME ui_private_headers_stay_in_their_folder
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} "-DPRIVATE_HEADERS=${TALUS_UI_PRIVATE_HEADERS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/private_headers_check.cmake)
set_tests_properties(ui_private_headers_stay_in_their_folder PROPERTIES LABELS ui)
