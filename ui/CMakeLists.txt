# The console's widgets: main window, 3D view, workspace, settings, and the screens of the sessions
# work. Qt6 Widgets/Charts plus VTK's rendering without its Qt5 module (see docs/vtk-in-qt6.md).
find_package(Qt6 6.4 REQUIRED COMPONENTS Concurrent)
find_package(X11 REQUIRED)

set(CMAKE_AUTOMOC ON)
add_library(talus_ui STATIC
  include/talus/ui/camera_preset.hpp
  include/talus/ui/console_settings.hpp
  include/talus/ui/clinical_labels.hpp
  include/talus/ui/display_probe.hpp
  include/talus/ui/emergency_stop_keys.hpp
  include/talus/ui/flow_layout.hpp
  include/talus/ui/main_window.hpp
  include/talus/ui/offscreen_vtk_widget.hpp
  include/talus/ui/platform_frame.hpp
  include/talus/ui/platform_scene.hpp
  include/talus/ui/platform_view.hpp
  include/talus/ui/playback_bar.hpp
  include/talus/ui/pose_playback.hpp
  include/talus/ui/profile_source.hpp
  include/talus/ui/settings_screen.hpp
  include/talus/ui/timed_pose.hpp
  include/talus/ui/translations.hpp
  include/talus/ui/view_screen.hpp
  include/talus/ui/violin_chart.hpp
  include/talus/ui/workspace_analysis.hpp
  include/talus/ui/workspace_screen.hpp
  include/talus/ui/wording.hpp
  src/clinical_labels.cpp
  src/console_settings.cpp
  src/display_probe.cpp
  src/emergency_stop_keys.cpp
  src/flow_layout.cpp
  src/main_window.cpp
  src/offscreen_vtk_widget.cpp
  src/platform_frame.cpp
  src/platform_scene.cpp
  src/platform_view.cpp
  src/playback_bar.cpp
  src/pose_playback.cpp
  src/profile_source.cpp
  src/settings_screen.cpp
  src/timed_pose.cpp
  src/translations.cpp
  src/view_screen.cpp
  src/violin_chart.cpp
  src/workspace_analysis.cpp
  src/workspace_screen.cpp
)
target_include_directories(talus_ui PUBLIC include)
# The clinical screens: patients, composer, run, replay (and the widgets only they use).
target_sources(talus_ui PRIVATE
  include/talus/ui/composer_screen.hpp
  include/talus/ui/exercise_editor.hpp
  include/talus/ui/exercise_list_model.hpp
  include/talus/ui/exercise_wording.hpp
  include/talus/ui/fault_banner.hpp
  include/talus/ui/leg_length_chart.hpp
  include/talus/ui/patient_form.hpp
  include/talus/ui/patient_table_model.hpp
  include/talus/ui/run_table_model.hpp
  include/talus/ui/run_table.hpp
  include/talus/ui/split_on_first_show.hpp
  include/talus/ui/patients_screen.hpp
  include/talus/ui/plan_checker.hpp
  include/talus/ui/plan_suggestion.hpp
  include/talus/ui/range_progress_chart.hpp
  include/talus/ui/replay_screen.hpp
  include/talus/ui/rom_assessment_editor.hpp
  include/talus/ui/run_report.hpp
  include/talus/ui/run_screen.hpp
  include/talus/ui/run_wording.hpp
  include/talus/ui/session_timeline.hpp
  src/composer_screen.cpp
  src/exercise_editor.cpp
  src/exercise_list_model.cpp
  src/exercise_wording.cpp
  src/fault_banner.cpp
  src/leg_length_chart.cpp
  src/round_ticks.cpp
  src/patient_form.cpp
  src/patient_table_model.cpp
  src/run_table_model.cpp
  src/run_table.cpp
  src/split_on_first_show.cpp
  src/patients_screen.cpp
  src/plan_checker.cpp
  src/plan_suggestion.cpp
  src/range_progress_chart.cpp
  src/replay_screen.cpp
  src/rom_assessment_editor.cpp
  src/run_report.cpp
  src/run_screen.cpp
  src/run_wording.cpp
  src/session_timeline.cpp
)
target_link_libraries(talus_ui PRIVATE Qt6::SerialPort nlohmann_json::nlohmann_json)
# End of the clinical screens.
target_link_libraries(talus_ui
  PUBLIC talus_clinic talus_device talus_sessions talus_kinematics talus_resources
         Qt6::Widgets Qt6::Charts Qt6::Gui Qt6::Concurrent
  PRIVATE ${VTK_LIBRARIES} X11::X11)
vtk_module_autoinit(TARGETS talus_ui MODULES ${VTK_LIBRARIES})

# English and Spanish, compiled into the library as :/i18n/talus_<lang>.qm: the console's words and the
# clinic's (its refusals and its messages are shown on these screens).
get_target_property(TALUS_CLINIC_DIR talus_clinic SOURCE_DIR)
get_target_property(TALUS_CLINIC_LISTED talus_clinic SOURCES)
set(TALUS_CLINIC_SOURCES)
foreach(source IN LISTS TALUS_CLINIC_LISTED)
  cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${TALUS_CLINIC_DIR})
  list(APPEND TALUS_CLINIC_SOURCES ${source})
endforeach()
get_target_property(TALUS_UI_SOURCES talus_ui SOURCES)
qt_add_translations(talus_ui
  TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/talus_en.ts
           ${PROJECT_SOURCE_DIR}/resources/translations/talus_es.ts
  SOURCES ${TALUS_UI_SOURCES} ${TALUS_CLINIC_SOURCES}
  INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR}/include ${TALUS_CLINIC_DIR}/include
  LUPDATE_OPTIONS -no-obsolete -locations none)

qt_add_resources(talus_ui talus_ui_icons
  PREFIX /icons
  BASE ${PROJECT_SOURCE_DIR}/resources/icons
  FILES ${PROJECT_SOURCE_DIR}/resources/icons/talus.svg)
