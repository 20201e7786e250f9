# The pushcert command line: parses flags, calls the library, writes files, sets exit codes.
add_executable(pushcert main.cpp stable_command.cpp)
target_link_libraries(pushcert PRIVATE pushcert_reports)
# The built command line is build/pushcert (docs/cli.md, README).
set_target_properties(pushcert PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
