# A project that uses an installed safetrack, as someone else's would:
# find_package, link the namespaced targets, include the installed headers.
cmake_minimum_required(VERSION 3.18)
project(safetrack_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(safetrack 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE safetrack::gl)  # and so ::render
