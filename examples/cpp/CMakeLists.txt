# A program built against the installed package only (no Ramus sources):
#   cmake --install build --prefix PREFIX
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-example
#   build-example/ramus_example [MESH] [OUT.png]
cmake_minimum_required(VERSION 3.25)
project(ramus_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(ramus CONFIG REQUIRED)
add_executable(ramus_example main.cpp)
target_link_libraries(ramus_example PRIVATE ramus::geometry ramus::frame)
