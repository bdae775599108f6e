# talus-cli driven as a user would: a child process, its stdout, stderr and exit status.
# Each part adds its own test file to talus_cli_tests below.
add_executable(talus_cli_tests
  cli_runner.cpp
  kinematics_cli_test.cpp
)
target_compile_definitions(talus_cli_tests PRIVATE
  TALUS_CLI="$<TARGET_FILE:talus-cli>"
  TALUS_RESOURCE_DIR="${TALUS_RESOURCE_DIR}")
target_link_libraries(talus_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
add_dependencies(talus_cli_tests talus-cli)
gtest_discover_tests(talus_cli_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-*/Postgres:*Postgres*.*")
talus_add_postgres_tests(talus_cli_tests)

# sessions/: validate, expand, patients, runs, replay (the store is filled through the library for replay).
target_sources(talus_cli_tests PRIVATE sessions_cli_test.cpp patient_ankle_axis_cli_test.cpp)
target_link_libraries(talus_cli_tests PRIVATE talus_records talus_test_support)

# The strict number parser behind every numeric option.
target_sources(talus_cli_tests PRIVATE number_options_cli_test.cpp)

# The clinic's database file: permissions, schema versions, text, damage, db check.
target_sources(talus_cli_tests PRIVATE clinic_files_cli_test.cpp)
target_link_libraries(talus_cli_tests PRIVATE SQLite::SQLite3)

# --help for talus-cli and each of its commands.
target_sources(talus_cli_tests PRIVATE help_cli_test.cpp)

# The console answers --help and --version without a display (it must not even try to open one).
if(TALUS_BUILD_UI)
  add_test(NAME console_help_without_display
    COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM sh -c
            "out=$(\"$0\" --help) && printf '%s' \"$out\" | grep -q -- --database && \"$0\" --version" $<TARGET_FILE:talus>)
endif()

# Statics and the paper's requirements: talus-cli statics, talus-cli requirements.
target_sources(talus_cli_tests PRIVATE statics_cli_test.cpp)

# Accounts and the audit trail: users, logins and their slowdown, audit list and verify.
target_sources(talus_cli_tests PRIVATE accounts_cli_test.cpp)
# Pain ratings, the pain stop rule and the CAIT questionnaire: talus-cli patients pain, pain-rule, cait.
target_sources(talus_cli_tests PRIVATE pain_cli_test.cpp)

# A clinic on a PostgreSQL server: --db URIs and db copy, against the server ctest starts.
target_sources(talus_cli_tests PRIVATE clinic_database_cli_test.cpp)
