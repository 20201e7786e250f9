# Exact geometry: everything here is decided in GMP rationals. The CGAL kernel
# templates are instantiated only in polygon.cpp to keep compile times low.
add_library(pushcert_geometry
  exact.cpp
  polygon.cpp
  slider.cpp
  contact.cpp
  polyhedral_cone.cpp
  positive_span.cpp
  composite_friction_cone.cpp
  stable.cpp
  cone_kernel.cpp
  velocity.cpp
  wrench_pieces.cpp
  triangulation.cpp
  boundary_piece.cpp
  outward_flattening.cpp
  b_spline.cpp
  loop_chaining.cpp
  hull_line_contacts.cpp
  drawing_assembly.cpp
  affine_map.cpp
  polygons_meet.cpp
  segment_distance.cpp
  random_polygon.cpp)
target_include_directories(pushcert_geometry PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/pushcert>)
target_link_libraries(pushcert_geometry PUBLIC CGAL::CGAL gmp)
