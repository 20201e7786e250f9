# Readers and writers: case files (JSON), results (JSON), figures (SVG).
add_library(pushcert_reports
  rational_literal.cpp
  json_document.cpp
  case_reader.cpp
  stable_json.cpp
  stable_svg.cpp
  output_files.cpp
  sha256.cpp
  certificate_json.cpp
  part_report.cpp
  markup.cpp)
# Scene files and plan renderings of the push planner.
target_sources(pushcert_reports PRIVATE scene_reader.cpp plan_json.cpp plan_svg.cpp)
target_include_directories(pushcert_reports PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pushcert>)
target_link_libraries(pushcert_reports PUBLIC pushcert_analysis nlohmann_json::nlohmann_json)
# The adversary's conservatism map figure (issue 4).
target_sources(pushcert_reports PRIVATE map_svg.cpp claim_reader.cpp)
