# Frame time of the 3D view during playback, and time to a usable window. Run under Xvfb (Mesa llvmpipe):
#   xvfb-run -a -s "-screen 0 1600x1000x24" build-ui/bench/ui/talus_ui_bench
add_executable(talus_ui_bench playback_frame_bench.cpp)
target_link_libraries(talus_ui_bench PRIVATE talus_ui benchmark::benchmark)
target_compile_definitions(talus_ui_bench PRIVATE TALUS_RESOURCE_DIR="${TALUS_RESOURCE_DIR}")

# What an edit of a 30-minute plan costs the composer, worker thread and UI thread apart. Headless:
#   QT_QPA_PLATFORM=offscreen build-screens/bench/ui/talus_composer_bench
add_executable(talus_composer_bench composer_revalidation_bench.cpp)
target_link_libraries(talus_composer_bench PRIVATE talus_ui benchmark::benchmark)
