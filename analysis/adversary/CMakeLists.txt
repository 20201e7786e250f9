# The support-distribution adversary: support distributions and their wrenches, the
# dedicated LP, the continuous search (NLopt, Ipopt), the exact witness check (MPFR for
# signs of sums of square roots), the threaded conservatism map, audits of claimed
# regions and the certified quasistatic simulator. The only library that links the
# optimizers.
add_library(pushcert_adversary
  support_distribution.cpp
  root_sign.cpp
  slack_facets.cpp
  origin_lp.cpp
  origin_lp_ipopt.cpp
  discrete_adversary.cpp
  continuous_search.cpp
  exact_witness.cpp
  probe.cpp
  quiet_ipopt.cpp
  conservatism_map.cpp
  envelope.cpp
  certified_region.cpp
  region_boundary.cpp
  compact_region.cpp
  audit.cpp
  quasistatic.cpp
  kernels.cpp)
find_package(Threads REQUIRED)
target_link_libraries(pushcert_adversary PUBLIC NLopt::nlopt PkgConfig::IPOPT mpfr Threads::Threads)
# The double inner loops (square roots, min reductions) vectorise with these; kernels.cpp
# holds doubles-only loops that decide nothing (kernels.h).
set_source_files_properties(kernels.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-fno-trapping-math;-fno-rounding-math;-fopenmp-simd")
