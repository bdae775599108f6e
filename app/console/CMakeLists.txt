# talus: the therapist console. talus-screenshots renders every screen to PNG for README (scripts/screenshots).
add_executable(talus main.cpp console_options.cpp)
target_link_libraries(talus PRIVATE talus_ui)
target_compile_definitions(talus PRIVATE TALUS_VERSION="${PROJECT_VERSION}")

add_executable(talus-screenshots screenshots_main.cpp console_options.cpp demo_clinic.cpp)
target_link_libraries(talus-screenshots PRIVATE talus_ui)
target_compile_definitions(talus-screenshots PRIVATE TALUS_VERSION="${PROJECT_VERSION}")
