# Precompiled headers (docs/performance.md, "The build"). Nearly every translation unit parses the
# same third-party headers: nlohmann/json (2.4 s alone with g++ -fsyntax-only), Eigen (1.8 s),
# yaml-cpp (1.5 s), GoogleTest and GoogleMock (2.2 s), CLI11 (2.6 s). Each group of targets below
# builds one precompiled header and its other targets reuse it, so those are parsed once per group
# instead of once per file.
#
# A precompiled header is included into every file of its targets, so it would hide a missing
# #include: configuring with -DLAYLEARN_PRECOMPILED_HEADERS=OFF builds without them, and the
# installed-package test (tests/install) builds examples/custom-layer against the headers alone.
option(LAYLEARN_PRECOMPILED_HEADERS "Parse the common third-party headers once per group of targets" ON)

set(laylearn_pch_standard
  <algorithm> <array> <chrono> <cmath> <cstdint> <filesystem> <fstream> <functional> <map>
  <memory> <mutex> <optional> <sstream> <stdexcept> <string> <string_view> <thread> <utility>
  <vector>)
set(laylearn_pch_library ${laylearn_pch_standard} <Eigen/Core> <nlohmann/json.hpp> <yaml-cpp/yaml.h>)

# laylearn_precompile(HEADERS h... TARGETS owner others...): the first target builds the header,
# the others reuse it (they must be compiled with the same flags: same kind of target, same options).
# GCC 12 reports false positives inside std::string's inlined copies once <string> comes from a
# precompiled header (-Warray-bounds, -Wstringop-overflow, -Wstringop-overread: the middle-end
# warnings of the family of GCC bug 105651, whose -Wrestrict the build already turns off); the
# build without precompiled headers keeps these warnings.
if(LAYLEARN_PRECOMPILED_HEADERS)
  target_compile_options(laylearn_warnings INTERFACE -Wno-array-bounds -Wno-stringop-overflow
                         -Wno-stringop-overread)
  # A reused header must see the same macros as its owner: Boost's CMake target defines this one
  # (it only turns off Windows auto-linking) for the rooms that link Boost, so every target that links the warnings gets it.
  target_compile_definitions(laylearn_warnings INTERFACE BOOST_ALL_NO_LIB)
endif()

function(laylearn_precompile)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "" "HEADERS;TARGETS")
  if(NOT LAYLEARN_PRECOMPILED_HEADERS)
    return()
  endif()
  list(POP_FRONT arg_TARGETS owner)
  target_precompile_headers(${owner} PRIVATE ${arg_HEADERS})
  foreach(t IN LISTS arg_TARGETS)
    target_precompile_headers(${t} REUSE_FROM ${owner})
  endforeach()
endfunction()
