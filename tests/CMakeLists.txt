# Boost.Test modules, one per file, mirroring the source folders. Each is a ctest test.
function(pushcert_test name source library)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${library} Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
    PUSHCERT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
    PUSHCERT_BINARY="$<TARGET_FILE:pushcert>")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

pushcert_test(exact_test geometry/exact_test.cpp pushcert_geometry)
pushcert_test(polygon_test geometry/polygon_test.cpp pushcert_geometry)
pushcert_test(polyhedral_cone_test geometry/polyhedral_cone_test.cpp pushcert_geometry)
pushcert_test(composite_friction_cone_test geometry/composite_friction_cone_test.cpp pushcert_geometry)
pushcert_test(stable_test geometry/stable_test.cpp pushcert_geometry)
pushcert_test(stable_property_test geometry/stable_property_test.cpp pushcert_geometry)
pushcert_test(control_system_test analysis/control_system_test.cpp pushcert_analysis)
pushcert_test(controllability_test analysis/controllability_test.cpp pushcert_reports)
pushcert_test(optimizer_backends_test analysis/optimizer_backends_test.cpp pushcert_analysis)
pushcert_test(rational_literal_test reports/rational_literal_test.cpp pushcert_reports)
pushcert_test(case_reader_test reports/case_reader_test.cpp pushcert_reports)
pushcert_test(bundled_cases_test reports/bundled_cases_test.cpp pushcert_reports)
pushcert_test(stable_svg_test reports/stable_svg_test.cpp pushcert_reports)
pushcert_test(cli_test app/cli_test.cpp pushcert_reports)
