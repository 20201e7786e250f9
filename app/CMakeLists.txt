# GMP's allocation on free lists, for both programs below.
add_subdirectory(alloc)

# The pushcert command line: parses flags, calls the library, writes files, sets exit codes.
add_executable(pushcert main.cpp stable_command.cpp certify_command.cpp steer_command.cpp
  batch_command.cpp design_command.cpp checker_process.cpp progress_bar.cpp plan_command.cpp
  adversary_cli.cpp probe_command.cpp map_command.cpp enlarge_command.cpp map_checkpoint.cpp audit_command.cpp generate_command.cpp import_command.cpp
  large_pages.cpp reproduce_command.cpp query_command.cpp simulate_command.cpp)
# Where `pushcert reproduce` finds the bundled cases unless told (--cases).
set_source_files_properties(reproduce_command.cpp PROPERTIES
  COMPILE_DEFINITIONS PUSHCERT_DEFAULT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
# The built command line is build/pushcert (docs/cli.md, README).
set_target_properties(pushcert PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# pushcert-check: the independent certificate checker (docs/certificates.md). It shares no
# code with the libraries above and links GMP only (with the allocation lists above). Its
# checking code is a library of its own (check/checker.h: the command line, and one
# certificate checked from texts), so that the Python package runs the same checker in
# process; the program is its main() and the allocation lists.
add_library(pushcert_checker STATIC check/checker.cpp check/region_check.cpp check/case.cpp check/json.cpp check/sha256.cpp)
target_link_libraries(pushcert_checker PUBLIC gmpxx gmp)
add_executable(pushcert-check check/main.cpp)
target_link_libraries(pushcert-check PRIVATE pushcert_checker pushcert_gmp_pool)
set_target_properties(pushcert-check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The Python package (app/python/, docs/python.md): an extension module over the same
# libraries and checker, built into build/python/pushcert/.
add_subdirectory(python)
