cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK config needs it (see docs/vtk-in-qt6.md).
project(talus VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(TALUS_BUILD_UI "Build the Qt6 console (needs Qt6 Widgets, Charts, VTK)" ON)
option(TALUS_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(TALUS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TALUS_BUILD_FUZZERS "Build the libFuzzer harnesses (clang; scripts/talus fuzz uses build-fuzz/)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(TALUS_BUILD_FUZZERS)
  # Every library a harness links is instrumented for coverage and checked by ASan and UBSan; assertions
  # (the code's and libstdc++'s bounds checks) stay on, since an assertion that fires is a finding.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -UNDEBUG -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
# libpq, PostgreSQL's client library (Debian libpq-dev), for a clinic database on a server.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
find_package(Threads REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core SerialPort)

# Where the shipped device profiles and protocol templates live, for programs run from the build tree.
set(TALUS_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")

add_subdirectory(resources)
add_subdirectory(kinematics)
add_subdirectory(sessions)
add_subdirectory(device)
add_subdirectory(clinic)
if(TALUS_BUILD_UI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets Charts LinguistTools Test)
  find_package(MPI COMPONENTS C)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore RenderingCore RenderingOpenGL2 RenderingUI
               InteractionStyle FiltersSources RenderingFreeType)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(TALUS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TALUS_BUILD_TESTS OR TALUS_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(TALUS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
