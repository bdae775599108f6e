# sessions/: expanding and validating a 30-minute plan; sustained 1 kHz logging through the sample writer, into
# an SQLite file and (run under pg_virtualenv) a PostgreSQL server over loopback.
add_executable(talus_sessions_bench sessions_bench.cpp)
target_link_libraries(talus_sessions_bench PRIVATE talus_records talus_resources benchmark::benchmark PkgConfig::LIBPQ)
