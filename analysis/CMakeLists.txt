# What the analysis subsystems share: the Case, Stable and the composite friction cone of
# every contact, poses and their motion. No I/O. The subsystems below each have their
# own folder and library; which library uses which is written in the top-level
# CMakeLists.txt.
add_library(pushcert_analysis stable_analysis.cpp pose.cpp)
target_include_directories(pushcert_analysis PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pushcert>)

add_subdirectory(controllability)
add_subdirectory(design)
add_subdirectory(adversary)
add_subdirectory(planning)
add_subdirectory(physics)
add_subdirectory(reproduction)
