# libFuzzer harnesses, one per parser of outside input, and their corpora (docs/fuzzing.md).
# With TALUS_BUILD_FUZZERS (clang, build-fuzz/ of `scripts/talus fuzz`): fuzz_<harness>, libFuzzer's own main.
# With TALUS_BUILD_TESTS (the normal build): fuzz_replay_<harness>, the same harness under replay_main.cpp,
# registered with ctest to replay corpus/<harness> and regressions/<harness>.
set(talus_fuzz_harnesses plan_parser profile_parser frame_decoder line_framer run_recovery audit_witness)

option(TALUS_FUZZ_CHECK_MESSAGES "The parser harnesses also fail on an error message that shows library text" OFF)

# The protocol's codec and framer straight from their sources: talus_device links Qt, which a fuzz build
# would otherwise have to compile with the sanitizers too, for three files that never touch it.
add_library(talus_fuzz_protocol STATIC
  ${PROJECT_SOURCE_DIR}/device/src/protocol/crc16.cpp
  ${PROJECT_SOURCE_DIR}/device/src/protocol/frame_codec.cpp
  ${PROJECT_SOURCE_DIR}/device/src/protocol/line_framer.cpp
)
target_include_directories(talus_fuzz_protocol PUBLIC ${PROJECT_SOURCE_DIR}/device/include)

# The audit witness's text and the anchors in it, from their sources for the same reason (talus_clinic
# links Qt Core and libsodium; these two files need neither).
add_library(talus_fuzz_audit_witness STATIC
  ${PROJECT_SOURCE_DIR}/clinic/src/audit_anchor.cpp
  ${PROJECT_SOURCE_DIR}/clinic/src/audit_witness_text.cpp
)
target_include_directories(talus_fuzz_audit_witness PUBLIC ${PROJECT_SOURCE_DIR}/clinic/include
                                                           ${PROJECT_SOURCE_DIR}/sessions/records/include)

function(talus_fuzz_link target harness)
  if(harness STREQUAL "plan_parser")
    target_link_libraries(${target} PRIVATE talus_plans)
  elseif(harness STREQUAL "profile_parser")
    target_link_libraries(${target} PRIVATE talus_kinematics)
  elseif(harness STREQUAL "run_recovery")
    target_link_libraries(${target} PRIVATE talus_records)
  elseif(harness STREQUAL "audit_witness")
    target_link_libraries(${target} PRIVATE talus_fuzz_audit_witness)
  else()
    target_link_libraries(${target} PRIVATE talus_fuzz_protocol)
  endif()
  if(TALUS_FUZZ_CHECK_MESSAGES)
    target_compile_definitions(${target} PRIVATE TALUS_FUZZ_CHECK_MESSAGES)
  endif()
endfunction()

if(TALUS_BUILD_FUZZERS)
  add_custom_target(talus_fuzzers)
  foreach(harness ${talus_fuzz_harnesses})
    add_executable(fuzz_${harness} ${harness}.cpp)
    target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
    talus_fuzz_link(fuzz_${harness} ${harness})
    add_dependencies(talus_fuzzers fuzz_${harness})
  endforeach()
endif()

if(TALUS_BUILD_TESTS)
  # Compiled once for the replays.
  add_library(talus_fuzz_replay_main STATIC replay_main.cpp)
  # CONFIGURE_DEPENDS: the first regression input of a harness adds its folder to the test by itself.
  file(GLOB regression_dirs CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*)
  foreach(harness ${talus_fuzz_harnesses})
    add_executable(fuzz_replay_${harness} ${harness}.cpp)
    target_link_libraries(fuzz_replay_${harness} PRIVATE talus_fuzz_replay_main)
    talus_fuzz_link(fuzz_replay_${harness} ${harness})
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${harness})
    if(${CMAKE_CURRENT_SOURCE_DIR}/regressions/${harness} IN_LIST regression_dirs)
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${harness})
    endif()
    add_test(NAME fuzz_replay_${harness} COMMAND fuzz_replay_${harness} ${inputs})
  endforeach()
endif()
