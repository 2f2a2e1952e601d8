# The replay page is kept as plain HTML for editing and compiled into the library.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS replay_page.html)
file(READ replay_page.html REPLAY_PAGE)
configure_file(replay_template.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/report/replay_template.hpp @ONLY)

# The 3D replay page (docs/report.md): its script imports three.js from the npm registry
# (web/package-lock.json pins the version), esbuild bundles the two into one file, and the page
# with the bundle inside it is compiled into the library. npm ci installs into the build folder
# (from npm's cache when it has the packages) whenever the lock file changes. Without npm
# (LAYLEARN_REPLAY3D=OFF, or npm not found) everything else builds and `laylearn replay` and
# `laylearn video` say the program was built without the page.
find_program(LAYLEARN_NPM npm)
if(LAYLEARN_NPM)
  set(replay3d_default ON)
else()
  set(replay3d_default OFF)
endif()
option(LAYLEARN_REPLAY3D "Build the 3D replay page (needs npm and the npm registry or its cache)"
       ${replay3d_default})
set(replay3d_page_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/report/replay3d_page.cpp)
if(LAYLEARN_REPLAY3D)
  if(NOT LAYLEARN_NPM)
    message(FATAL_ERROR "LAYLEARN_REPLAY3D is ON but npm was not found: the 3D replay page bundles "
                        "three.js with it (scripts/install-deps.sh installs nodejs and npm)")
  endif()
  set(web_src ${CMAKE_CURRENT_SOURCE_DIR}/web)
  set(web_out ${CMAKE_CURRENT_BINARY_DIR}/web)
  # The commands below run in web_out (WORKING_DIRECTORY), which the build enters before any
  # command of the rule runs, so it must exist already in a fresh build tree.
  file(MAKE_DIRECTORY ${web_out})
  add_custom_command(
    OUTPUT ${web_out}/node_modules/.package-lock.json
    COMMAND ${CMAKE_COMMAND} -E make_directory ${web_out}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${web_src}/package.json ${web_src}/package-lock.json ${web_out}
    COMMAND ${LAYLEARN_NPM} ci --no-audit --no-fund --prefer-offline --loglevel=error
    WORKING_DIRECTORY ${web_out}
    DEPENDS ${web_src}/package.json ${web_src}/package-lock.json
    COMMENT "npm ci: three.js and esbuild for the 3D replay page"
    VERBATIM)
  add_custom_command(
    OUTPUT ${web_out}/replay3d.bundle.js
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${web_src}/replay3d.js ${web_out}/replay3d.js
    COMMAND ${web_out}/node_modules/.bin/esbuild replay3d.js --bundle --minify --format=iife
            --target=es2020 --charset=ascii --log-level=warning --outfile=replay3d.bundle.js
    WORKING_DIRECTORY ${web_out}
    DEPENDS ${web_src}/replay3d.js ${web_out}/node_modules/.package-lock.json
    COMMENT "esbuild: the 3D replay page's script with three.js"
    VERBATIM)
  add_custom_command(
    OUTPUT ${replay3d_page_cpp}
    COMMAND ${CMAKE_COMMAND} -DTEMPLATE=${web_src}/replay3d_page.html -DSCRIPT=${web_out}/replay3d.bundle.js
            -DOUT=${replay3d_page_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
    DEPENDS ${web_src}/replay3d_page.html ${web_out}/replay3d.bundle.js
            ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
    COMMENT "The 3D replay page into the report library"
    VERBATIM)
else()
  message(STATUS "laylearn: the 3D replay page is not built (LAYLEARN_REPLAY3D=OFF or no npm)")
  file(WRITE ${replay3d_page_cpp}.tmp
       "// Generated: this build has no 3D replay page (LAYLEARN_REPLAY3D=OFF or no npm).\n"
       "#include \"report/replay3d.hpp\"\n#include <stdexcept>\n"
       "namespace laylearn {\nbool replay3d_built() { return false; }\n"
       "std::string replay3d_template() {\n  throw std::runtime_error(\"this laylearn was built "
       "without the 3D replay page: install npm (scripts/install-deps.sh) and build again\");\n}\n"
       "}  // namespace laylearn\n")
  file(COPY_FILE ${replay3d_page_cpp}.tmp ${replay3d_page_cpp} ONLY_IF_DIFFERENT)
endif()

# Reads run directories only: it links core, never learn, eval, tasks or robot. It runs
# gnuplot for plots, and chromium and ffmpeg for the 3D page's checks and the videos.
add_library(laylearn_report
  headless_browser.cpp
  inline_svg.cpp
  gnuplot.cpp
  live_page.cpp
  plot.cpp
  replay.cpp
  replay3d.cpp
  ${replay3d_page_cpp}
  report.cpp
  report_json.cpp
  report_markdown.cpp
  run_reader.cpp
  subprocess.cpp
  trace.cpp
  video.cpp)
target_include_directories(laylearn_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(laylearn_report PUBLIC laylearn_core PRIVATE $<BUILD_INTERFACE:laylearn_warnings>)
