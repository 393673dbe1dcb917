# tests/: GoogleTest unit and scene tests, one executable per folder, plus the
# install/consumer test. Scenes are small: every test finishes in seconds.
find_package(GTest REQUIRED)
include(GoogleTest)

# tbmdem_add_test_executable(NAME SOURCES sources... LIBS libs... [LABELS labels...])
#
# A suite is compiled in batches of files (TBMDEM_GLUE_UNITY_BUILD). The closed-form suites
# each define their scene's constants (kRadius, kEc) for a reader of that one file, so each
# file's tests (and its using-declarations) live in a namespace named after the file, where
# they cannot collide in a batch (solver_tests in batches instead of one file at a time:
# 174 → 85 s summed, 139 → 79 s wall, Release).
#
# The sanitizer tree (TBMDEM_SANITIZE) holds only the suites that run under the
# sanitizers: a suite labelled no-sanitizer is neither built nor listed there, which
# keeps scripts/test.sh's second build to what it runs (CI's time budget).
function(tbmdem_add_test_executable name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(TBMDEM_SANITIZE AND "no-sanitizer" IN_LIST T_LABELS)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  # TBB for every suite: the shared precompiled header includes its headers, whose inline
  # functions call into libtbb when the sanitizer tree compiles a suite unoptimized.
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main TBB::tbb tbmdem_build_flags
                        tbmdem_glue_flags)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # tests/common/...
  set_target_properties(${name} PROPERTIES UNITY_BUILD "${TBMDEM_GLUE_UNITY_BUILD}")
  target_compile_definitions(${name} PRIVATE TBMDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET tbm)  # not in the sanitizer tree
    target_compile_definitions(${name} PRIVATE TBMDEM_TBM_PROGRAM="$<TARGET_FILE:tbm>")
    add_dependencies(${name} tbm)
  endif()
  # One precompiled header for every suite: the first suite builds it, the rest reuse it.
  get_property(pch_owner GLOBAL PROPERTY TBMDEM_TEST_PCH_OWNER)
  if(pch_owner)
    tbmdem_precompile(${name} REUSE_FROM ${pch_owner})
  else()
    tbmdem_precompile(${name} JSON GTEST)
    set_property(GLOBAL PROPERTY TBMDEM_TEST_PCH_OWNER ${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  # Labels are set by a script ctest reads after the discovered tests: CMake 3.25's
  # gtest_discover_tests flattens a list in PROPERTIES, so "lab;no-sanitizer" became
  # LABELS lab and a stray property, and scripts/test.sh's -LE no-sanitizer let heavy
  # suites into the sanitizer run.
  if(T_LABELS)
    set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${label_script} "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
  endif()
endfunction()

add_subdirectory(solver)
foreach(folder models lab stability golden optimizer apps robustness)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

# Another CMake project finds the installed package and links the solver (Release tree only).
if(NOT TBMDEM_SANITIZE)
add_test(NAME install_and_consume
         COMMAND ${CMAKE_COMMAND}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake)
set_tests_properties(install_and_consume PROPERTIES LABELS "no-sanitizer" TIMEOUT 600)
endif()
