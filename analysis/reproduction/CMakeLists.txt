# The reproduction of the paper: one experiment per claim, over every subsystem.
add_library(pushcert_reproduction reproduction.cpp experiments.cpp items.cpp control_system_items.cpp point_contact_items.cpp
  stable_controllability_items.cpp planning_items.cpp mechanics_items.cpp finding_items.cpp
  physics_items.cpp physics_cases.cpp line_contact_support.cpp)
