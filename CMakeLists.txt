cmake_minimum_required(VERSION 3.20)
project(pushcert VERSION 0.1.0 LANGUAGES CXX)

# Layers, in dependency order (each a library target, tests last):
#   geometry  <- analysis <- reports <- app (the pushcert command line)
# geometry: exact predicates and constructions (CGAL, GMP rationals); no I/O.
# analysis: mechanics and controllability built on geometry; no I/O; links the
#           optimizers (NLopt, Ipopt).
# reports:  readers and writers (JSON case files, JSON results, SVG figures).
# app:      flag parsing, exit codes.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# CGAL's own build-type warning is noise for a header-only use.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.71 REQUIRED COMPONENTS unit_test_framework)

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(geometry)
add_subdirectory(analysis)
add_subdirectory(reports)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
