# The programs' allocation on per-thread free lists, linked by pushcert and
# pushcert-check, not by the libraries, which leave allocation to the program that uses
# them: GMP's numbers (gmp_pool.h; a no-op with PUSHCERT_FREE_LISTS off) and operator
# new and delete (new_delete.cpp, an object library so that its definitions replace the
# standard ones; linked only with PUSHCERT_FREE_LISTS on).
add_library(pushcert_gmp_pool STATIC gmp_pool.cpp)
target_include_directories(pushcert_gmp_pool PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(pushcert_gmp_pool PUBLIC gmp)
if(NOT PUSHCERT_FREE_LISTS)
  target_compile_definitions(pushcert_gmp_pool PRIVATE PUSHCERT_NO_FREE_LISTS)
endif()
add_library(pushcert_new_delete OBJECT new_delete.cpp)
