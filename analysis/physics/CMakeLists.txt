# The physics engine branch: pushes simulated in Box2D (top-down, feet under Coulomb
# friction with the table, a kinematic line pusher), trajectories in Eigen matrices.
# The only library that links Box2D.
add_library(pushcert_physics feet.cpp push_simulation.cpp validation_campaign.cpp)
find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(pushcert_physics PUBLIC box2d::box2d Eigen3::Eigen)
# The package's version (Box2D 2.4.1's b2_version still reads 2.4.0).
set_source_files_properties(push_simulation.cpp PROPERTIES COMPILE_DEFINITIONS PUSHCERT_BOX2D_VERSION="${box2d_VERSION}")
