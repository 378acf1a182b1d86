# Two programs on the installed lxengine, built against the installed tree
# the way a user's project would be (make test-install builds them so):
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=/where/it/is/installed
cmake_minimum_required(VERSION 3.25)
project(lxengine_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(lxengine 0.1 REQUIRED)

add_executable(list_cells list_cells.cpp)
target_link_libraries(list_cells PRIVATE lxengine::esm)

add_executable(render_cell render_cell.cpp)
target_link_libraries(render_cell PRIVATE lxengine::engine)
