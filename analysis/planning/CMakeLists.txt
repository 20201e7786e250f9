# The stable-pushing planner of Section 4: scenes, controls per contact, collision
# tests, the search, the verifier and the exact-goal refinement.
add_library(pushcert_planning motion.cpp collision.cpp search.cpp verify.cpp refine.cpp)
