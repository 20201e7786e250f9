# Boost.Test modules, one per file, in folders mirroring the source folders. Each is a
# ctest test; `library` is the lowest library the module needs (the modules that read
# case files use the readers of pushcert_reports).
function(pushcert_test name source library)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${library} Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
    PUSHCERT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
    PUSHCERT_BINARY="$<TARGET_FILE:pushcert>")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# geometry/
pushcert_test(exact_test geometry/exact_test.cpp pushcert_geometry)
pushcert_test(polygon_test geometry/polygon_test.cpp pushcert_geometry)
pushcert_test(polyhedral_cone_test geometry/polyhedral_cone_test.cpp pushcert_geometry)
pushcert_test(positive_span_test geometry/positive_span_test.cpp pushcert_geometry)
pushcert_test(composite_friction_cone_test geometry/composite_friction_cone_test.cpp pushcert_geometry)
pushcert_test(stable_test geometry/stable_test.cpp pushcert_geometry)
pushcert_test(stable_property_test geometry/stable_property_test.cpp pushcert_geometry)
pushcert_test(cone_kernel_test geometry/cone_kernel_test.cpp pushcert_geometry)
pushcert_test(triangulation_test geometry/triangulation_test.cpp pushcert_geometry)
pushcert_test(outward_flattening_test geometry/outward_flattening_test.cpp pushcert_geometry)
pushcert_test(drawing_assembly_test geometry/drawing_assembly_test.cpp pushcert_geometry)

# analysis/
pushcert_test(pose_test analysis/pose_test.cpp pushcert_analysis)

# analysis/controllability/
pushcert_test(control_system_test analysis/controllability/control_system_test.cpp pushcert_controllability)
pushcert_test(controllability_test analysis/controllability/controllability_test.cpp pushcert_reports)
pushcert_test(steering_test analysis/controllability/steering_test.cpp pushcert_controllability)
pushcert_test(point_contact_test analysis/controllability/point_contact_test.cpp pushcert_reports)
pushcert_test(verdict_pipeline_test analysis/controllability/verdict_pipeline_test.cpp pushcert_reports)

# analysis/design/
pushcert_test(minimal_sets_test analysis/design/minimal_sets_test.cpp pushcert_reports)
pushcert_test(robustness_test analysis/design/robustness_test.cpp pushcert_reports)

# analysis/adversary/
pushcert_test(optimizer_backends_test analysis/adversary/optimizer_backends_test.cpp pushcert_adversary)
pushcert_test(root_sign_test analysis/adversary/root_sign_test.cpp pushcert_adversary)
pushcert_test(pressure_polygon_test analysis/adversary/pressure_polygon_test.cpp pushcert_adversary)
pushcert_test(origin_lp_test analysis/adversary/origin_lp_test.cpp pushcert_adversary)
pushcert_test(discrete_adversary_test analysis/adversary/discrete_adversary_test.cpp pushcert_adversary)
pushcert_test(exact_witness_test analysis/adversary/exact_witness_test.cpp pushcert_adversary)
pushcert_test(probe_test analysis/adversary/probe_test.cpp pushcert_adversary)
pushcert_test(adversary_campaign_test analysis/adversary/adversary_campaign_test.cpp pushcert_adversary)
pushcert_test(conservatism_map_test analysis/adversary/conservatism_map_test.cpp pushcert_adversary)
pushcert_test(envelope_test analysis/adversary/envelope_test.cpp pushcert_adversary)
pushcert_test(region_boundary_test analysis/adversary/region_boundary_test.cpp pushcert_adversary)
pushcert_test(certified_region_campaign_test analysis/adversary/certified_region_campaign_test.cpp pushcert_reports)
pushcert_test(quasistatic_test analysis/adversary/quasistatic_test.cpp pushcert_adversary)

# analysis/planning/
pushcert_test(plan_test analysis/planning/plan_test.cpp pushcert_reports)

# analysis/physics/
pushcert_test(push_simulation_test analysis/physics/push_simulation_test.cpp pushcert_reports)
pushcert_test(validation_campaign_test analysis/physics/validation_campaign_test.cpp pushcert_reports)

# analysis/reproduction/ (the readers of pushcert_reports give it the bundled inputs)
# The three tests that rerun the reproduction's experiments whole (about 90 s in
# Release) can be left out of a tree, as the sanitizer run does (fifteen times slower there).
option(PUSHCERT_WHOLE_REPRODUCTION_TESTS "build and run the tests that rerun the reproduction whole" ON)
if(PUSHCERT_WHOLE_REPRODUCTION_TESTS)
  pushcert_test(reproduction_test analysis/reproduction/reproduction_test.cpp pushcert_reports)
  pushcert_test(mechanics_items_test analysis/reproduction/mechanics_items_test.cpp pushcert_reports)
endif()

# reports/
pushcert_test(rational_literal_test reports/rational_literal_test.cpp pushcert_reports)
pushcert_test(json_document_test reports/json_document_test.cpp pushcert_reports)
pushcert_test(fingerprint_test reports/fingerprint_test.cpp pushcert_reports)
pushcert_test(case_reader_test reports/case_reader_test.cpp pushcert_reports)
pushcert_test(bundled_cases_test reports/bundled_cases_test.cpp pushcert_reports)
pushcert_test(library_cases_test reports/library_cases_test.cpp pushcert_reports)
pushcert_test(part_report_test reports/part_report_test.cpp pushcert_reports)
pushcert_test(part_overview_svg_test reports/part_overview_svg_test.cpp pushcert_reports)
pushcert_test(results_database_test reports/results_database_test.cpp pushcert_reports)
pushcert_test(library_index_test reports/library_index_test.cpp pushcert_reports)
pushcert_test(stable_svg_test reports/stable_svg_test.cpp pushcert_reports)
pushcert_test(format_json_test reports/format_json_test.cpp pushcert_reports)
pushcert_test(json_text_test reports/json_text_test.cpp pushcert_reports)
pushcert_test(scene_reader_test reports/scene_reader_test.cpp pushcert_reports)
pushcert_test(dxf_reader_test reports/dxf_reader_test.cpp pushcert_reports)
pushcert_test(svg_reader_test reports/svg_reader_test.cpp pushcert_reports)
pushcert_test(outline_reader_test reports/outline_reader_test.cpp pushcert_reports)
pushcert_test(dxf_export_test reports/dxf_export_test.cpp pushcert_reports)

# app/: the command line and the checker, run as processes.
pushcert_test(cli_test app/cli_test.cpp pushcert_reports)
add_dependencies(cli_test pushcert)
pushcert_test(checker_test app/checker_test.cpp pushcert_reports)
pushcert_test(check_case_test app/check/case_test.cpp pushcert_checker)
target_include_directories(check_case_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(checker_test PRIVATE PUSHCERT_CHECK_BINARY="$<TARGET_FILE:pushcert-check>")
add_dependencies(checker_test pushcert pushcert-check)
# Certified regions: the checker's binary, and its library for the in-process property test.
pushcert_test(region_check_test app/region_check_test.cpp pushcert_checker)
target_include_directories(region_check_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(region_check_test PRIVATE PUSHCERT_CHECK_BINARY="$<TARGET_FILE:pushcert-check>")
add_dependencies(region_check_test pushcert-check)
pushcert_test(bad_input_catalogue_test app/bad_input_catalogue_test.cpp pushcert_reports)
target_compile_definitions(bad_input_catalogue_test PRIVATE PUSHCERT_CHECK_BINARY="$<TARGET_FILE:pushcert-check>")
add_dependencies(bad_input_catalogue_test pushcert pushcert-check)
pushcert_test(certify_cli_test app/certify_cli_test.cpp pushcert_reports)
target_compile_definitions(certify_cli_test PRIVATE PUSHCERT_CHECK_BINARY="$<TARGET_FILE:pushcert-check>")
add_dependencies(certify_cli_test pushcert pushcert-check)
pushcert_test(batch_cli_test app/batch_cli_test.cpp pushcert_reports)
add_dependencies(batch_cli_test pushcert pushcert-check)
target_compile_definitions(batch_cli_test PRIVATE PUSHCERT_CHECK_BINARY="$<TARGET_FILE:pushcert-check>")
pushcert_test(query_cli_test app/query_cli_test.cpp pushcert_reports)
add_dependencies(query_cli_test pushcert pushcert-check)
pushcert_test(batch_parallel_test app/batch_parallel_test.cpp pushcert_reports)
add_dependencies(batch_parallel_test pushcert pushcert-check)
pushcert_test(report_browser_test app/report_browser_test.cpp pushcert_reports)
add_dependencies(report_browser_test pushcert pushcert-check)
pushcert_test(plan_cli_test app/plan_cli_test.cpp pushcert_reports)
add_dependencies(plan_cli_test pushcert)
pushcert_test(adversary_cli_test app/adversary_cli_test.cpp pushcert_reports)
pushcert_test(simulate_cli_test app/simulate_cli_test.cpp pushcert_reports)
pushcert_test(enlarge_cli_test app/enlarge_cli_test.cpp pushcert_reports)
target_compile_definitions(enlarge_cli_test PRIVATE PUSHCERT_CHECK_BINARY="$<TARGET_FILE:pushcert-check>")
add_dependencies(enlarge_cli_test pushcert pushcert-check)
pushcert_test(full_disk_test app/full_disk_test.cpp pushcert_reports)
pushcert_test(reproduce_cli_test app/reproduce_cli_test.cpp pushcert_reports)
add_dependencies(reproduce_cli_test pushcert)
if(PUSHCERT_WHOLE_REPRODUCTION_TESTS)
  pushcert_test(reproduction_current_test app/reproduction_current_test.cpp pushcert_reports)
  target_compile_definitions(reproduction_current_test PRIVATE PUSHCERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(reproduction_current_test pushcert)
endif()
add_dependencies(full_disk_test pushcert pushcert-check)
# app/alloc/ (the free lists; not in a build without them)
if(PUSHCERT_FREE_LISTS)
  pushcert_test(gmp_pool_test app/alloc/gmp_pool_test.cpp pushcert_gmp_pool)
  pushcert_test(new_delete_test app/alloc/new_delete_test.cpp pushcert_new_delete)
endif()
add_dependencies(adversary_cli_test pushcert pushcert-check)
add_dependencies(simulate_cli_test pushcert pushcert-check)

# The layout: every #include of the sources resolves, respects the order between the
# libraries written in the top-level CMakeLists.txt, and no include loop exists. The
# libraries, their folders and their direct dependencies come from the targets
# themselves, so the test checks the tree against what CMake links.
set(library_graph "")
set(graph_targets ${PUSHCERT_LIBRARIES} pushcert pushcert-check pushcert_checker pushcert_gmp_pool pushcert_new_delete)
if(TARGET pushcert_python)
  list(APPEND graph_targets pushcert_python)
else()
  # The Python module is not built in this tree (PUSHCERT_PYTHON=OFF); its folder still
  # holds its source, whose includes are checked against the links it is made with.
  string(APPEND library_graph "pushcert_python|${PUSHCERT_PYTHON_DIR}|$<JOIN:${PUSHCERT_PYTHON_SOURCES},;>|"
    "$<JOIN:${PUSHCERT_PYTHON_LINKS},;>\n")
endif()
foreach(target IN LISTS graph_targets)
  string(APPEND library_graph "${target}|$<TARGET_PROPERTY:${target},SOURCE_DIR>|"
    "$<JOIN:$<TARGET_PROPERTY:${target},SOURCES>,;>|"
    "$<JOIN:$<FILTER:$<TARGET_PROPERTY:${target},LINK_LIBRARIES>,INCLUDE,^pushcert_>,;>\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/library_graph.txt CONTENT "${library_graph}")
add_executable(include_graph_test layout/include_graph_test.cpp)
target_link_libraries(include_graph_test PRIVATE Boost::unit_test_framework)
target_compile_definitions(include_graph_test PRIVATE BOOST_TEST_DYN_LINK
  PUSHCERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PUSHCERT_LIBRARY_GRAPH="${CMAKE_CURRENT_BINARY_DIR}/library_graph.txt")
add_test(NAME include_graph_test COMMAND include_graph_test)

# cmake --install and find_package(pushcert) from a program outside the tree.
add_test(NAME install_consumer_test
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
          -DWORK=${PROJECT_BINARY_DIR}/install_consumer "-DFLAGS=${CMAKE_CXX_FLAGS}"
          "-DLINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_consumer.cmake)

# Benchmarks: built, run by hand, never timed as tests (left out of the sanitizer builds).
if(PUSHCERT_BENCHMARKS)
  add_executable(pipeline_bench bench/pipeline_bench.cpp)
  target_link_libraries(pipeline_bench PRIVATE pushcert_reports)
  add_executable(plan_bench bench/plan_bench.cpp)
  target_link_libraries(plan_bench PRIVATE pushcert_reports)
  target_compile_definitions(plan_bench PRIVATE PUSHCERT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
  add_executable(differential_bench bench/differential_bench.cpp)
  target_link_libraries(differential_bench PRIVATE pushcert_reports)
  add_executable(results_database_bench bench/results_database_bench.cpp)
  target_link_libraries(results_database_bench PRIVATE pushcert_reports)
  add_executable(adversary_bench bench/adversary_bench.cpp)
  target_link_libraries(adversary_bench PRIVATE pushcert_adversary)
  add_executable(physics_calibration_bench bench/physics_calibration_bench.cpp)
  target_link_libraries(physics_calibration_bench PRIVATE pushcert_reports)
  target_compile_definitions(physics_calibration_bench PRIVATE PUSHCERT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
endif()

# The part-library generator (pushcert generate).
pushcert_test(random_polygon_test geometry/random_polygon_test.cpp pushcert_geometry)
pushcert_test(random_case_test reports/random_case_test.cpp pushcert_reports)
pushcert_test(generate_cli_test app/generate_cli_test.cpp pushcert_reports)
add_dependencies(generate_cli_test pushcert pushcert-check)

# Drawings in (pushcert import, docs/import.md).
pushcert_test(import_cli_test app/import_cli_test.cpp pushcert_reports)
add_dependencies(import_cli_test pushcert pushcert-check)

# Results back into the drawing (certify --dxf, design --dxf; docs/export.md), and the
# drawings read by an independent reader, ezdxf (its audit), when Python has it.
pushcert_test(dxf_export_cli_test app/dxf_export_cli_test.cpp pushcert_reports)
add_dependencies(dxf_export_cli_test pushcert)
add_test(NAME dxf_ezdxf_audit_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/app/dxf_ezdxf_audit.py $<TARGET_FILE:pushcert>
          ${PROJECT_SOURCE_DIR}/cases ${CMAKE_CURRENT_BINARY_DIR}/dxf_ezdxf_audit)

# The Python package (app/python/, docs/python.md): its pytest files, one ctest test per
# file, run by the interpreter the module is built for against build/python.
if(TARGET pushcert_python)
  file(GLOB python_tests CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/python ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS python_tests)
    string(REGEX REPLACE "^test_(.*)\\.py$" "python_\\1_test" name ${file})
    add_test(NAME ${name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/${file}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PUSHCERT_CLI=$<TARGET_FILE:pushcert>;PUSHCERT_SOURCE_DIR=${PROJECT_SOURCE_DIR};PUSHCERT_BUILD_DIR=${PROJECT_BINARY_DIR};MPLBACKEND=Agg")
  endforeach()
endif()
