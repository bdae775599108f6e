# clinic/: what the console's start costs to check the audit trail against its witness, by trail length.
add_executable(talus_clinic_bench audit_witness_bench.cpp)
target_link_libraries(talus_clinic_bench PRIVATE talus_clinic benchmark::benchmark)
