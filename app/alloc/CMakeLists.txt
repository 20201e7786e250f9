# The programs' allocation of GMP numbers on per-thread free lists (gmp_pool.h): linked
# by pushcert and pushcert-check, not by the libraries, which leave allocation to the
# program that uses them.
add_library(pushcert_gmp_pool STATIC gmp_pool.cpp)
target_include_directories(pushcert_gmp_pool PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(pushcert_gmp_pool PUBLIC gmp)
