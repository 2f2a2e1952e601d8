cmake_minimum_required(VERSION 3.25)
project(laylearn VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(LAYLEARN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LAYLEARN_BUILD_TESTS "Build the test suite" ON)
option(LAYLEARN_BUILD_BENCH "Build the benchmarks" ON)
# The Python package (python/, docs/python.md). Off under the sanitizers: an extension built with
# AddressSanitizer cannot be loaded into the uninstrumented python3 (ASan must come first in the
# process), so the sanitize preset leaves it out.
if(LAYLEARN_SANITIZE)
  set(python_default OFF)
else()
  set(python_default ON)
endif()
option(LAYLEARN_BUILD_PYTHON "Build the laylearn Python package (pybind11, docs/python.md)"
       ${python_default})
if(LAYLEARN_BUILD_PYTHON)
  # The Python extension module links the rooms' static libraries into a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(mujoco REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math's distributions (core/stats)

# Warnings as errors on the project's own code only (an interface target every room links).
add_library(laylearn_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false positives inside std::string (GCC bug 105651).
target_compile_options(laylearn_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Werror -Wno-restrict)
if(LAYLEARN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Paths the programs and tests find the project's data at (overridable at run time, see docs).
set(LAYLEARN_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# The rooms, in dependency order: a room only links rooms listed before it.
foreach(room core field learn eval robot tasks report runs layered compare live reproduce cli)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/${room}/CMakeLists.txt")
    add_subdirectory(src/${room})
  endif()
endforeach()
include(cmake/install.cmake)  # the installable package (docs/library.md)
include(cmake/precompiled_headers.cmake)
# The room libraries (install.cmake's list, laylearn_core first) share one precompiled header.
laylearn_precompile(HEADERS ${laylearn_pch_library} TARGETS ${laylearn_libraries})
laylearn_precompile(HEADERS ${laylearn_pch_library} <CLI/CLI.hpp> TARGETS laylearn)

if(LAYLEARN_BUILD_TESTS)
  enable_testing()
endif()
if(LAYLEARN_BUILD_PYTHON)
  add_subdirectory(python)  # the Python package, above every room (docs/python.md)
endif()
if(LAYLEARN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(LAYLEARN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
