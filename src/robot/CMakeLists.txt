include(${CMAKE_CURRENT_SOURCE_DIR}/perception.cmake)
