# Controllability and STLC of contact sets (Props. 1-5, Theorems 1-7) with their exact
# witnesses, the fast exact verdict pipeline for many sets, and Prop. 2's steering.
add_library(pushcert_controllability control_system.cpp controllability.cpp verdict_pipeline.cpp point_contact.cpp
  steering.cpp)
