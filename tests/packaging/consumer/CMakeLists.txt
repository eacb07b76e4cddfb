# A project outside dilatant that uses the installed package (tests/packaging/install_test.sh).
cmake_minimum_required(VERSION 3.20)
project(dilatant_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(dilatant 0.1 REQUIRED)
add_executable(two_particles two_particles.cpp)
target_link_libraries(two_particles PRIVATE dilatant::engine dilatant::version)
