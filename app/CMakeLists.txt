# GMP's allocation on free lists, for both programs below.
add_subdirectory(alloc)

# The pushcert command line: parses flags, calls the library, writes files, sets exit codes.
add_executable(pushcert main.cpp stable_command.cpp certify_command.cpp steer_command.cpp
  batch_command.cpp design_command.cpp checker_process.cpp progress_bar.cpp plan_command.cpp
  adversary_cli.cpp probe_command.cpp map_command.cpp map_checkpoint.cpp audit_command.cpp generate_command.cpp
  large_pages.cpp reproduce_command.cpp)
# Where `pushcert reproduce` finds the bundled cases unless told (--cases).
set_source_files_properties(reproduce_command.cpp PROPERTIES
  COMPILE_DEFINITIONS PUSHCERT_DEFAULT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
# The built command line is build/pushcert (docs/cli.md, README).
set_target_properties(pushcert PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# pushcert-check: the independent certificate checker (docs/certificates.md). It shares no
# code with the libraries above and links GMP only (with the allocation lists above).
add_executable(pushcert-check check/main.cpp check/checker.cpp check/case.cpp check/json.cpp check/sha256.cpp)
target_link_libraries(pushcert-check PRIVATE pushcert_gmp_pool gmpxx gmp)
set_target_properties(pushcert-check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
