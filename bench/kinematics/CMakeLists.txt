add_executable(talus_kinematics_bench kinematics_bench.cpp)
target_compile_definitions(talus_kinematics_bench PRIVATE TALUS_RESOURCE_DIR="${TALUS_RESOURCE_DIR}")
target_link_libraries(talus_kinematics_bench PRIVATE talus_kinematics benchmark::benchmark)

# The search behind paper.json; built on demand (ninja talus_fit_paper_geometry).
add_executable(talus_fit_paper_geometry EXCLUDE_FROM_ALL fit_paper_geometry.cpp)
target_link_libraries(talus_fit_paper_geometry PRIVATE talus_kinematics)

# The search behind default.json; built on demand (ninja talus_default_geometry_search).
add_executable(talus_default_geometry_search EXCLUDE_FROM_ALL default_geometry_search.cpp)
target_link_libraries(talus_default_geometry_search PRIVATE talus_kinematics)
