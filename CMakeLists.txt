cmake_minimum_required(VERSION 3.20)
project(pushcert VERSION 0.1.0 LANGUAGES CXX)

# Layers: geometry <- analysis <- reports <- app (the command line), each folder a
# library target, tests last. analysis/ holds what its subsystems share and one folder
# and library per subsystem (controllability, design, adversary, planning). The order
# between the libraries is written once, below the add_subdirectory calls, and drawn
# in docs/architecture.md; tests/layout checks every #include against it.
# geometry: exact predicates and constructions (CGAL, GMP rationals); no I/O.
# analysis: mechanics, controllability, the adversary, the planner and the physics
#           engine; no I/O; only the adversary links the optimizers (NLopt, Ipopt), only
#           physics links Box2D.
# reports:  readers and writers (JSON case files, JSON results, SVG figures, HTML).
# app:      flag parsing, exit codes; app/check is the independent checker.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# CGAL's own build-type warning is noise for a header-only use.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

find_package(CGAL REQUIRED)
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
# pugixml parses SVG drawings (reports/svg_reader.cpp) and keeps attribute text as written.
find_package(pugixml REQUIRED)
# dxflib writes DXF drawings (reports/dxf_export.cpp, `--dxf` of certify and design).
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)
find_package(Boost 1.71 REQUIRED COMPONENTS unit_test_framework)

add_compile_options(-Wall -Wextra -Wpedantic)
# The two programs keep freed small blocks on per-thread free lists (app/alloc/): GMP's
# numbers and operator new's blocks. Off for sanitizer builds, whose allocators must see
# every allocation and free.
option(PUSHCERT_FREE_LISTS "pushcert and pushcert-check allocate small blocks from free lists" ON)
option(PUSHCERT_BENCHMARKS "build the benchmarks of tests/bench/" ON)
# The Python package (app/python/, docs/python.md). Its extension module is a shared
# object that links the project's static libraries, so they are compiled as position-
# independent code; -fno-semantic-interposition keeps the compiler inlining and calling
# directly within them as it does for the programs (no symbol of theirs is interposed).
# Off in the sanitizer trees, which do not build the module.
option(PUSHCERT_PYTHON "build the Python package (pybind11) into build/python/pushcert" ON)
if(PUSHCERT_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()
include(GNUInstallDirs)

add_subdirectory(geometry)
add_subdirectory(analysis)
add_subdirectory(reports)
add_subdirectory(app)

# Which library uses which: the one statement of the dependency order between the
# project's libraries (the subfolders link only external packages). A library may
# include the headers of those it reaches here, and no others.
target_link_libraries(pushcert_analysis PUBLIC pushcert_geometry)
target_link_libraries(pushcert_controllability PUBLIC pushcert_analysis)
target_link_libraries(pushcert_design PUBLIC pushcert_controllability pushcert_adversary)
target_link_libraries(pushcert_adversary PUBLIC pushcert_analysis)
target_link_libraries(pushcert_planning PUBLIC pushcert_analysis)
target_link_libraries(pushcert_physics PUBLIC pushcert_adversary)
target_link_libraries(pushcert_reproduction PUBLIC pushcert_design pushcert_adversary pushcert_planning
  pushcert_physics)
target_link_libraries(pushcert_reports PUBLIC pushcert_design pushcert_adversary pushcert_planning
  pushcert_physics pushcert_reproduction)
target_link_libraries(pushcert PRIVATE pushcert_reports pushcert_gmp_pool)
if(PUSHCERT_FREE_LISTS)
  target_link_libraries(pushcert PRIVATE pushcert_new_delete)
  target_link_libraries(pushcert-check PRIVATE pushcert_new_delete)
endif()
set(PUSHCERT_LIBRARIES pushcert_geometry pushcert_analysis pushcert_controllability pushcert_design
  pushcert_adversary pushcert_planning pushcert_physics pushcert_reproduction pushcert_reports)

# Installation: headers, libraries, the two executables and a CMake package, so that
# find_package(pushcert) gives pushcert::pushcert_geometry, _analysis, _controllability,
# _design, _adversary, _planning, _physics, _reproduction and _reports.
include(CMakePackageConfigHelpers)
install(TARGETS ${PUSHCERT_LIBRARIES} EXPORT pushcertTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS pushcert pushcert-check RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(layer geometry analysis reports)
  install(DIRECTORY ${layer} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pushcert FILES_MATCHING PATTERN "*.h")
endforeach()
set(PUSHCERT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pushcert)
install(EXPORT pushcertTargets NAMESPACE pushcert:: DESTINATION ${PUSHCERT_CMAKE_DIR})
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/pushcertConfig.cmake.in CONTENT [[
@PACKAGE_INIT@
include(CMakeFindDependencyMacro)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_dependency(CGAL)
find_dependency(NLopt)
find_dependency(Threads)
find_dependency(nlohmann_json 3.10)
find_dependency(SQLite3)
find_dependency(box2d 2.4)
find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(pugixml)
find_dependency(PkgConfig)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)
include("${CMAKE_CURRENT_LIST_DIR}/pushcertTargets.cmake")
]] @ONLY)
configure_package_config_file(${PROJECT_BINARY_DIR}/pushcertConfig.cmake.in
  ${PROJECT_BINARY_DIR}/pushcertConfig.cmake INSTALL_DESTINATION ${PUSHCERT_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pushcertConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pushcertConfig.cmake ${PROJECT_BINARY_DIR}/pushcertConfigVersion.cmake
  DESTINATION ${PUSHCERT_CMAKE_DIR})

enable_testing()
add_subdirectory(tests)
