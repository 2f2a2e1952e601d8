include(${CMAKE_CURRENT_SOURCE_DIR}/learners.cmake)
