# Install.PackageAndExample (tests/CMakeLists.txt): `cmake --install` into a fresh prefix, build
# examples/custom-layer against the installed package (find_package(laylearn)), run it, and run
# the installed program, which must find its data under the prefix (docs/library.md).
# Run with -P and -D BUILD_DIR, SOURCE_DIR, WORK_DIR, GENERATOR, CXX_COMPILER.
cmake_minimum_required(VERSION 3.25)

function(run what)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f include/laylearn/core/task.hpp include/laylearn/layered/stack.hpp
          include/laylearn/tasks/task_registry.hpp bin/laylearn
          share/laylearn/models/scene.xml share/laylearn/configs/gait-space.yaml)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()
file(GLOB config ${prefix}/lib*/cmake/laylearn/laylearnConfig.cmake)
file(GLOB version ${prefix}/lib*/cmake/laylearn/laylearnConfigVersion.cmake)
if(NOT config OR NOT version)
  message(FATAL_ERROR "no laylearnConfig.cmake and version file under ${prefix}/lib*/cmake/laylearn")
endif()

# The example, outside the source tree's build, against the prefix only.
run("configuring examples/custom-layer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/custom-layer
    -B ${WORK_DIR}/example -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_PREFIX_PATH=${prefix})
run("building examples/custom-layer" ${CMAKE_COMMAND} --build ${WORK_DIR}/example -j 2)
run("running examples/custom-layer" ${CMAKE_COMMAND} -E env --unset=LAYLEARN_DATA_DIR
    ${WORK_DIR}/example/custom-layer ${SOURCE_DIR}/examples/custom-layer/throw.yaml
    ${WORK_DIR}/throw-run)
message(STATUS "custom-layer:\n${out}")
foreach(layer near far)
  if(NOT out MATCHES "${layer}: angle = [-0-9.e]+ speed = [-0-9.e]+; score (-[0-9.e]+)")
    message(FATAL_ERROR "custom-layer printed no result for layer ${layer}:\n${out}")
  endif()
  # Learned: the mean miss on the 50 final throws is under half a metre (each release has noise).
  if(CMAKE_MATCH_1 LESS -0.5)
    message(FATAL_ERROR "layer ${layer} misses by ${CMAKE_MATCH_1} m on average:\n${out}")
  endif()
endforeach()

# The installed program reads its prefix's share/laylearn, not the source tree it was built from.
run("laylearn version" ${CMAKE_COMMAND} -E env --unset=LAYLEARN_DATA_DIR ${prefix}/bin/laylearn version)
if(NOT out MATCHES "data: ${prefix}/share/laylearn\n")
  message(FATAL_ERROR "the installed laylearn does not read ${prefix}/share/laylearn:\n${out}")
endif()
run("laylearn robot info" ${CMAKE_COMMAND} -E env --unset=LAYLEARN_DATA_DIR ${prefix}/bin/laylearn robot info)
if(NOT out MATCHES "${prefix}/share/laylearn/models")
  message(FATAL_ERROR "laylearn robot info did not load the model from ${prefix}/share/laylearn:\n${out}")
endif()
# LAYLEARN_DATA_DIR still overrides.
run("laylearn version" ${CMAKE_COMMAND} -E env LAYLEARN_DATA_DIR=${SOURCE_DIR} ${prefix}/bin/laylearn version)
if(NOT out MATCHES "data: ${SOURCE_DIR}\n")
  message(FATAL_ERROR "LAYLEARN_DATA_DIR=${SOURCE_DIR} did not override:\n${out}")
endif()

# The Python package (docs/python.md), when the build has it: importable from the prefix alone,
# finding the prefix's data and program, and learning a layer of a shipped config.
if(PYTHON_PACKAGE)
  file(GLOB package ${prefix}/lib/python3/dist-packages/laylearn/_laylearn*.so)
  if(NOT package)
    message(FATAL_ERROR "the Python package is not installed under ${prefix}/lib/python3/dist-packages/laylearn")
  endif()
  file(WRITE ${WORK_DIR}/use_package.py [=[
import laylearn
print("data:", laylearn.data_dir())
print("program:", laylearn.program())
r = laylearn.learn(laylearn.data_dir() / "configs" / "quadratic.yaml", "py-run")
print("score:", r.score)
]=])
  run("python3 use_package.py" ${CMAKE_COMMAND} -E env --unset=LAYLEARN_DATA_DIR
      PYTHONPATH=${prefix}/lib/python3/dist-packages ${PYTHON_PACKAGE} ${WORK_DIR}/use_package.py)
  if(NOT out MATCHES "data: ${prefix}/share/laylearn\nprogram: ${prefix}/bin/laylearn\nscore: -[0-9]")
    message(FATAL_ERROR "the installed Python package does not use ${prefix}:\n${out}")
  endif()
endif()
