# Fixture design: minimal contact sets and their margins under friction and COF
# uncertainty.
add_library(pushcert_design minimal_sets.cpp robustness.cpp fixture_design.cpp certified_design.cpp)
