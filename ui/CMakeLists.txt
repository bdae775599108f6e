# The console's widgets, one folder per screen or role: Qt6 Widgets/Charts plus VTK's rendering without its
# Qt5 module (see docs/vtk-in-qt6.md). What the screens do underneath is the clinic library's (clinic/).
#
# Code includes a header by its folder, from this directory: #include "composer/composer_screen.hpp". Each
# folder says which of its headers the other folders (and app/, bench/) may include; the rest are its own,
# included only from inside it and by its tests (the ui_private_headers test checks that).
find_package(Qt6 6.4 REQUIRED COMPONENTS Concurrent)
find_package(X11 REQUIRED)

set(CMAKE_AUTOMOC ON)
add_library(talus_ui STATIC)
target_include_directories(talus_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# talus_ui_folder(FOLDER PUBLIC headers... PRIVATE headers... SOURCES files...): names relative to FOLDER.
# The private headers are collected in the global property TALUS_UI_PRIVATE_HEADERS.
function(talus_ui_folder folder)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "PUBLIC;PRIVATE;SOURCES")
  foreach(list PUBLIC PRIVATE SOURCES)
    list(TRANSFORM arg_${list} PREPEND ${folder}/)
  endforeach()
  target_sources(talus_ui PRIVATE ${arg_PUBLIC} ${arg_PRIVATE} ${arg_SOURCES})
  set_property(GLOBAL APPEND PROPERTY TALUS_UI_PRIVATE_HEADERS ${arg_PRIVATE})
endfunction()

# Wording, layouts and labels every screen uses, and the table of runs two screens share.
talus_ui_folder(common
  PUBLIC clinical_labels.hpp dialog_guard.hpp elided_label.hpp enter_submits.hpp event_wording.hpp
         exercise_wording.hpp flow_layout.hpp
         key_bindings.hpp run_table.hpp run_table_model.hpp run_wording.hpp split_on_first_show.hpp
         translations.hpp wording.hpp
  SOURCES clinical_labels.cpp dialog_guard.cpp elided_label.cpp enter_submits.cpp event_wording.cpp
          exercise_wording.cpp flow_layout.cpp key_bindings.cpp run_table.cpp run_table_model.cpp run_wording.cpp split_on_first_show.cpp
          translations.cpp)
# The 3D view: the VTK scene, the offscreen VTK widget, the platform view, playback, and the 3D view screen.
talus_ui_folder(view3d
  PUBLIC camera_preset.hpp display_probe.hpp offscreen_vtk_widget.hpp platform_frame.hpp platform_view.hpp
         playback_bar.hpp pose_playback.hpp timed_pose.hpp view_screen.hpp
  PRIVATE platform_scene.hpp
  SOURCES display_probe.cpp offscreen_vtk_widget.cpp platform_frame.cpp platform_scene.cpp platform_view.cpp
          playback_bar.cpp pose_playback.cpp timed_pose.cpp view_screen.cpp)
talus_ui_folder(charts
  PUBLIC axis_force_chart.hpp bounded_trace_chart.hpp leg_length_chart.hpp outcome_progress_chart.hpp range_progress_chart.hpp
         violin_chart.hpp
  PRIVATE legend_fit.hpp round_ticks.hpp thinned_points.hpp
  SOURCES axis_force_chart.cpp bounded_trace_chart.cpp leg_length_chart.cpp legend_fit.cpp outcome_progress_chart.cpp range_progress_chart.cpp
          round_ticks.cpp thinned_points.cpp violin_chart.cpp)
talus_ui_folder(patients
  PUBLIC patients_screen.hpp
  PRIVATE cait_form.hpp pain_rule_editor.hpp patient_form.hpp patient_table_model.hpp
          rom_assessment_editor.hpp
  SOURCES cait_form.cpp pain_rule_editor.cpp patient_form.cpp patient_table_model.cpp patients_screen.cpp
          rom_assessment_editor.cpp)
talus_ui_folder(composer
  PUBLIC composer_screen.hpp plan_checker.hpp session_timeline.hpp
  PRIVATE exercise_editor.hpp exercise_list_model.hpp
  SOURCES composer_screen.cpp exercise_editor.cpp exercise_list_model.cpp plan_checker.cpp
          session_timeline.cpp)
talus_ui_folder(run
  PUBLIC run_screen.hpp
  PRIVATE acknowledge_panel.hpp fault_banner.hpp jog_panel.hpp pain_panel.hpp pre_session_checklist.hpp
          speed_control.hpp
  SOURCES acknowledge_panel.cpp fault_banner.cpp jog_panel.cpp pain_panel.cpp pre_session_checklist.cpp
          run_screen.cpp speed_control.cpp)
# Who uses the console: the login, the first admin, the lock after idle time (with its own emergency stop).
talus_ui_folder(login
  PUBLIC console_session.hpp first_admin_dialog.hpp idle_watch.hpp lock_screen.hpp login_panel.hpp
         first_admin_panel.hpp
  SOURCES console_session.cpp first_admin_dialog.cpp first_admin_panel.cpp idle_watch.cpp lock_screen.cpp
          login_panel.cpp)
talus_ui_folder(replay
  PUBLIC replay_screen.hpp
  PRIVATE run_pain_wording.hpp run_report.hpp run_summary_model.hpp
  SOURCES replay_screen.cpp run_pain_wording.cpp run_report.cpp run_summary_model.cpp)
talus_ui_folder(workspace
  PUBLIC workspace_analysis.hpp workspace_screen.hpp
  PRIVATE requirements_table_model.hpp
  SOURCES requirements_table_model.cpp workspace_analysis.cpp workspace_screen.cpp)
talus_ui_folder(settings
  PUBLIC accounts_panel.hpp console_settings.hpp profile_source.hpp settings_screen.hpp waiting_run_logs_panel.hpp
  PRIVATE user_table_model.hpp waiting_run_log_model.hpp
  SOURCES accounts_panel.cpp console_settings.cpp profile_source.cpp settings_screen.cpp user_table_model.cpp
          waiting_run_log_model.cpp waiting_run_logs_panel.cpp)
# The main window, which owns the clinic, the run service, the plan document and the emergency-stop keys.
talus_ui_folder(shell
  PUBLIC corner_emergency_stop.hpp device_activity_indicator.hpp emergency_stop_keys.hpp keyboard_help.hpp main_window.hpp
  PRIVATE key_binding_table_model.hpp
  SOURCES corner_emergency_stop.cpp device_activity_indicator.cpp emergency_stop_keys.cpp key_binding_table_model.cpp keyboard_help.cpp
          main_window.cpp)

target_link_libraries(talus_ui
  PUBLIC talus_clinic talus_device talus_records talus_kinematics talus_resources
         Qt6::Widgets Qt6::Charts Qt6::Gui Qt6::Concurrent
  PRIVATE Qt6::SerialPort nlohmann_json::nlohmann_json ${VTK_LIBRARIES} X11::X11)
vtk_module_autoinit(TARGETS talus_ui MODULES ${VTK_LIBRARIES})

# English and Spanish, compiled into the library as :/i18n/talus_<lang>.qm: the console's words and the
# clinic's (its refusals and its messages are shown on these screens).
get_target_property(TALUS_CLINIC_DIR talus_clinic SOURCE_DIR)
get_target_property(TALUS_CLINIC_LISTED talus_clinic SOURCES)
set(TALUS_CLINIC_SOURCES "")
foreach(source IN LISTS TALUS_CLINIC_LISTED)
  cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${TALUS_CLINIC_DIR})
  list(APPEND TALUS_CLINIC_SOURCES ${source})
endforeach()
get_target_property(TALUS_UI_SOURCES talus_ui SOURCES)
qt_add_translations(talus_ui
  TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/talus_en.ts
           ${PROJECT_SOURCE_DIR}/resources/translations/talus_es.ts
  SOURCES ${TALUS_UI_SOURCES} ${TALUS_CLINIC_SOURCES}
  INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR} ${TALUS_CLINIC_DIR}/include
  LUPDATE_OPTIONS -no-obsolete -locations none)

qt_add_resources(talus_ui talus_ui_icons
  PREFIX /icons
  BASE ${PROJECT_SOURCE_DIR}/resources/icons
  FILES ${PROJECT_SOURCE_DIR}/resources/icons/talus.svg)
