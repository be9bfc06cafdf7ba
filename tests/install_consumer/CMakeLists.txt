# Another project using an installed hallway (tests/install_check.sh): find_package and one target.
cmake_minimum_required(VERSION 3.20)
project(hallway_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(hallway 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hallway::localizer)
# The consumer's own localizer/ folder (a header named like one of hallway's) is on its include
# path: hallway's installed headers must not pick it up.
target_include_directories(consumer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
