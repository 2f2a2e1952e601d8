# `cmake --install build/release --prefix P` (docs/library.md): the headers under
# P/include/laylearn/<room>/, the static libraries, P/bin/laylearn, models/ and configs/ under
# P/share/laylearn/ (where an installed program looks, core/data_dir.hpp: bin/../share/laylearn),
# and the CMake package laylearnConfig.cmake with namespaced targets laylearn::<room>.
include(CMakePackageConfigHelpers)

set(laylearn_rooms core field learn eval robot tasks report runs layered compare live reproduce)
set(laylearn_libraries)
foreach(room IN LISTS laylearn_rooms)
  set_target_properties(laylearn_${room} PROPERTIES EXPORT_NAME ${room})
  add_library(laylearn::${room} ALIAS laylearn_${room})
  list(APPEND laylearn_libraries laylearn_${room})
  install(DIRECTORY src/${room}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/laylearn/${room}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "web" EXCLUDE)
endforeach()
# The renderer (robot/scene_render.hpp) is a library of the robot room's, with Mesa behind it.
set_target_properties(laylearn_render PROPERTIES EXPORT_NAME render)
add_library(laylearn::render ALIAS laylearn_render)
list(APPEND laylearn_libraries laylearn_render)
# Everything at once: laylearn::laylearn.
add_library(laylearn_all INTERFACE)
target_link_libraries(laylearn_all INTERFACE ${laylearn_libraries})
set_target_properties(laylearn_all PROPERTIES EXPORT_NAME laylearn)
add_library(laylearn::laylearn ALIAS laylearn_all)

install(TARGETS ${laylearn_libraries} laylearn_all EXPORT laylearnTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The layout the program's data rule relies on: bin/laylearn beside share/laylearn.
install(TARGETS laylearn RUNTIME DESTINATION bin)
set(LAYLEARN_INSTALL_DATA_DIR share/laylearn)
install(DIRECTORY models configs DESTINATION ${LAYLEARN_INSTALL_DATA_DIR})

set(laylearn_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/laylearn)
install(EXPORT laylearnTargets NAMESPACE laylearn:: DESTINATION ${laylearn_cmake_dir})
configure_package_config_file(cmake/laylearnConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/laylearnConfig.cmake
  INSTALL_DESTINATION ${laylearn_cmake_dir}
  PATH_VARS LAYLEARN_INSTALL_DATA_DIR)
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/laylearnConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/laylearnConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/laylearnConfigVersion.cmake
        DESTINATION ${laylearn_cmake_dir})
