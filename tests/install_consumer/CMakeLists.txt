# Another project using an installed hallway (tests/install_check.sh): find_package and one target.
cmake_minimum_required(VERSION 3.20)
project(hallway_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(hallway 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hallway::localizer)
