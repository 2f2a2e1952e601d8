# The replay page is kept as plain HTML for editing and compiled into the library.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS replay_page.html)
file(READ replay_page.html REPLAY_PAGE)
configure_file(replay_template.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/report/replay_template.hpp @ONLY)

# Reads run directories only: it links core, never learn, eval, tasks or robot.
add_library(laylearn_report
  plot.cpp
  replay.cpp
  report.cpp
  report_json.cpp
  report_markdown.cpp
  run_reader.cpp
  statistics.cpp
  trace.cpp)
target_include_directories(laylearn_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(laylearn_report PUBLIC laylearn_core PRIVATE laylearn_warnings)
