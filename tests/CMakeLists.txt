include(GoogleTest)

# The interpreter the tests run scripts/*.py with: Debian's, which has the python3-yaml the
# scripts import (scripts/debian-packages.txt), not whichever python3 is first on PATH; another
# with -DLAYLEARN_SCRIPT_PYTHON=...
if(EXISTS /usr/bin/python3)
  set(laylearn_script_python_default /usr/bin/python3)
else()
  set(laylearn_script_python_default python3)
endif()
set(LAYLEARN_SCRIPT_PYTHON "${laylearn_script_python_default}" CACHE STRING
    "The Python the tests run scripts/*.py with (it needs PyYAML)")
set(laylearn_script_python "${LAYLEARN_SCRIPT_PYTHON}")

# One test executable per room, each from the *_test.cpp files in tests/<room>/.
# laylearn_add_tests(room libs...) is called by tests/<room>/CMakeLists.txt.
function(laylearn_add_tests room)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  add_executable(${room}_tests ${sources})
  target_link_libraries(${room}_tests PRIVATE ${ARGN} GTest::gtest_main GTest::gmock laylearn_warnings)
  target_compile_definitions(${room}_tests PRIVATE
    LAYLEARN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LAYLEARN_BINARY="$<TARGET_FILE_DIR:laylearn>/laylearn"
    LAYLEARN_SCRIPT_PYTHON="${laylearn_script_python}")
  gtest_discover_tests(${room}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

set(test_targets)
foreach(room core field learn learners eval robot tasks layered report live cli)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt")
    add_subdirectory(${room})
    list(APPEND test_targets ${room}_tests)
  endif()
endforeach()
# The test executables share one precompiled header (cmake/precompiled_headers.cmake).
laylearn_precompile(HEADERS ${laylearn_pch_library} <gtest/gtest.h> <gmock/gmock.h>
                    TARGETS ${test_targets})

# The body/physics seam (docs/architecture.md): MuJoCo's types and calls stay inside src/robot/;
# every other room talks to the simulated robot through robot/'s interface.
add_test(NAME Architecture.OnlyTheRobotRoomUsesMuJoCo
  COMMAND sh -c "if grep -rnE 'mj[A-Z][A-Za-z]*|mj[a-z]*_[a-z]|<mujoco/' --include='*.cpp' --include='*.hpp' \
    $(ls -d ${PROJECT_SOURCE_DIR}/src/*/ | grep -v '/robot/$'); then echo 'MuJoCo used outside src/robot/' >&2; exit 1; fi"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The installable package (docs/library.md): install into a fresh prefix, build and run
# examples/custom-layer against it, and check the installed program reads the prefix's data;
# with the Python package built, that it imports from the prefix and learns (docs/python.md).
if(LAYLEARN_BUILD_PYTHON)
  # The interpreter python/CMakeLists.txt builds the package for (it sets the default).
  set(laylearn_python_for_install_test "${Python3_EXECUTABLE}")
else()
  set(laylearn_python_for_install_test "")
endif()
# Not under the sanitize preset (CMakePresets.json): the example would link ASan-built static
# libraries without -fsanitize.
add_test(NAME Install.PackageAndExample
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test "-DGENERATOR=${CMAKE_GENERATOR}"
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER} "-DPYTHON_PACKAGE=${laylearn_python_for_install_test}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(Install.PackageAndExample PROPERTIES LABELS install TIMEOUT 600)
