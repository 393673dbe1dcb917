# Precompiled headers for the build's own targets (not for consumers of the installed
# package). The third-party headers that most files include cost GCC 12 1.4–2.1 s each
# to parse per file at -O3 (measured one by one: Eigen/Dense 2.1, nlohmann/json 1.9,
# Boost.Program_options 1.9, GoogleTest 1.4, oneTBB 1.4 s), which made header parsing
# the largest share of a clean build — the biggest part of CI's time. Precompiled, they
# are parsed once per target (once for all test suites, which share one): measured
# back to back, apps/tbm/cut_command.cpp 9.8 → 6.3 s, solver/engine/src/simulation.cpp 5.4 →
# 3.5 s, tests/solver/checkpoint_test.cpp 8.2 → 7.0 s. Turning them off
# (-DTBMDEM_PRECOMPILED_HEADERS=OFF) changes no object code, only the build time.
option(TBMDEM_PRECOMPILED_HEADERS "Precompile the common third-party headers" ON)

set(TBMDEM_PCH_ENGINE
    <algorithm> <cmath> <cstdint> <functional> <memory> <sstream> <string> <vector>
    <Eigen/Core> <Eigen/Geometry> <tbb/task_arena.h> <tbb/parallel_for.h>)
set(TBMDEM_PCH_JSON <nlohmann/json.hpp> <filesystem> <fstream> <iostream>)

# tbmdem_precompile(TARGET [JSON] [PROGRAM_OPTIONS] [GTEST] [REUSE_FROM OTHER])
function(tbmdem_precompile target)
  if(NOT TBMDEM_PRECOMPILED_HEADERS)
    return()
  endif()
  cmake_parse_arguments(P "JSON;PROGRAM_OPTIONS;GTEST" "REUSE_FROM" "" ${ARGN})
  if(P_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${P_REUSE_FROM})
    return()
  endif()
  set(headers ${TBMDEM_PCH_ENGINE})
  if(P_JSON)
    list(APPEND headers ${TBMDEM_PCH_JSON})
  endif()
  if(P_PROGRAM_OPTIONS)
    list(APPEND headers <boost/program_options.hpp>)
  endif()
  if(P_GTEST)
    list(APPEND headers <gtest/gtest.h>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()
