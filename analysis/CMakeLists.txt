# Mechanics and controllability on top of the exact geometry; no I/O.
# NLopt and Ipopt are linked here for the support-distribution adversary.
add_library(pushcert_analysis
  stable_analysis.cpp
  control_system.cpp
  controllability.cpp
  steering.cpp
  robustness.cpp
  point_contact.cpp
  verdict_pipeline.cpp)
# The push planner of Section 4 (plan_*.h).
target_sources(pushcert_analysis PRIVATE plan_motion.cpp plan_collision.cpp plan_search.cpp plan_verify.cpp
  plan_refine.cpp)
target_include_directories(pushcert_analysis PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pushcert>)
target_link_libraries(pushcert_analysis PUBLIC pushcert_geometry Eigen3::Eigen
  NLopt::nlopt PkgConfig::IPOPT)
# The support-distribution adversary (issue 4): distributions, exact root-sum signs (MPFR).
target_sources(pushcert_analysis PRIVATE support_distribution.cpp root_sign.cpp adversary.cpp
  conservatism_map.cpp audit.cpp quasistatic.cpp)
target_link_libraries(pushcert_analysis PUBLIC mpfr)
find_package(Threads REQUIRED)
target_link_libraries(pushcert_analysis PUBLIC Threads::Threads)
# The adversary's double inner loops (square roots, min reductions) vectorise with these;
# that file holds doubles-only kernels that decide nothing (analysis/adversary_kernels.h).
target_sources(pushcert_analysis PRIVATE adversary_kernels.cpp)
set_source_files_properties(adversary_kernels.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-fno-trapping-math;-fno-rounding-math;-fopenmp-simd")
