# A program outside the pushcert tree, built against an installed pushcert.
cmake_minimum_required(VERSION 3.20)
project(pushcert_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(pushcert 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pushcert::pushcert_reports)
