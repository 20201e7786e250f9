# Readers and writers: case, scene and claim files (JSON), results (JSON), figures
# (SVG) and reports (HTML). The mechanics come from the analysis libraries.
add_library(pushcert_reports
  rational_literal.cpp
  json_document.cpp
  json_text.cpp
  case_reader.cpp
  stable_json.cpp
  stable_svg.cpp
  output_files.cpp
  sha256.cpp
  certificate_json.cpp
  part_report.cpp
  markup.cpp
  scene_reader.cpp
  plan_json.cpp
  plan_svg.cpp
  map_svg.cpp
  claim_reader.cpp
  case_writer.cpp
  random_case.cpp
  reproduction_report.cpp
  certify_document.cpp
  design_json.cpp
  steer_json.cpp
  refutation_json.cpp
  map_json.cpp
  cor_plane_svg.cpp
  region_json.cpp
  region_svg.cpp
  length_unit.cpp
  read_drawing.cpp
  dxf_reader.cpp
  svg_reader.cpp
  outline_reader.cpp
  drawing_reader.cpp
  part_case.cpp
  drawing_import.cpp)
target_include_directories(pushcert_reports PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pushcert>)
target_link_libraries(pushcert_reports PUBLIC nlohmann_json::nlohmann_json PRIVATE pugixml::pugixml)
