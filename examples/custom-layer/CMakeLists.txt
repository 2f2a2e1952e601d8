# A program built on an installed laylearn (docs/library.md): its own task and learner,
# registered beside the shipped ones, learned as a two-layer stack.
#   cmake --install build/release --prefix /opt/laylearn
#   cmake -S examples/custom-layer -B /tmp/custom-layer -DCMAKE_PREFIX_PATH=/opt/laylearn
#   cmake --build /tmp/custom-layer && /tmp/custom-layer/custom-layer \
#     examples/custom-layer/throw.yaml /tmp/throw-run
cmake_minimum_required(VERSION 3.25)
project(custom_layer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(laylearn 0.1 REQUIRED)

add_executable(custom-layer main.cpp throw_task.cpp one_plus_one.cpp)
target_link_libraries(custom-layer PRIVATE laylearn::laylearn)
