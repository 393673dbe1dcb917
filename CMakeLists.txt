cmake_minimum_required(VERSION 3.25)
project(tbmdem VERSION 0.1.0
        DESCRIPTION "DEM linear cutting test and TBM cutterhead design toolkit"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)   # -std=c++20 (GCC still contracts a*b+c into FMA in C++: results are the
                                # same for one binary on any thread count, not across compilers or ISAs)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TBMDEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TBMDEM_BUILD_TESTS "Build the GoogleTest suite" ON)
set(TBMDEM_ARCH "x86-64-v3" CACHE STRING
    "Value for -march (x86-64-v3 = AVX2+FMA; 'native' for this CPU; empty for the compiler default)")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(TBB 2021 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)

# Flags every tbmdem target gets; linked as $<BUILD_INTERFACE:...> so consumers
# of the installed package do not inherit them.
add_library(tbmdem_build_flags INTERFACE)
target_compile_options(tbmdem_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
# -fno-math-errno lets GCC vectorize sqrt in the pair pass (DESIGN.md, "What makes
# it fast here"); -fno-trapping-math lets it evaluate both sides of a select (we never
# trap on floating-point exceptions). Neither changes any IEEE result.
target_compile_options(tbmdem_build_flags INTERFACE -fno-math-errno -fno-trapping-math -fopenmp-simd)
if(TBMDEM_ARCH AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(tbmdem_build_flags INTERFACE -march=${TBMDEM_ARCH})
endif()
# UBSan without its four pointer checks (alignment, null, nonnull-attribute,
# returns-nonnull-attribute): they instrument every load and store, and were three quarters
# of its compile time (solver/scenes/src/linear_cutting.cpp at -O1: 4.4 s plain, 5.7 with ASan, 9.9 with
# ASan + UBSan, 6.9 without those four). ASan still reports a dereference of a null pointer
# (not a reference bound to one), and x86-64 loads a misaligned double correctly. The checks
# that find numerical bugs stay: signed overflow, shifts, bounds, division by zero, invalid
# bool and enum values, unreachable code and missing returns. float-cast-overflow, which
# -fsanitize=undefined leaves out, is added: a double outside an integer's range cast to it
# (a cell index from a NaN or a runaway coordinate).
if(TBMDEM_SANITIZE)
  target_compile_options(tbmdem_build_flags INTERFACE -fsanitize=address,undefined,float-cast-overflow
                         -fno-sanitize=alignment,null,nonnull-attribute,returns-nonnull-attribute
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined,float-cast-overflow)
  target_link_options(tbmdem_build_flags INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()

# The glue — the tbm program's commands and the test suites — drives the libraries: it
# parses options, reads files, formats reports and checks results; the engine and the
# optimizers it calls are compiled in the libraries, which keep the build type's -O3
# (the glue's objects define no engine function: nm shows only std::function and
# unique_ptr wrappers of engine types). Release compiles the glue at
# TBMDEM_GLUE_OPTIMIZATION: a clean build's compile time 545 → 483 s summed (314 → 280 s
# wall on 2 cores), the same run times and bits (interleaved lab suite and `tbm cut`).
set(TBMDEM_GLUE_OPTIMIZATION "-O1" CACHE STRING
    "Optimization flag of the tbm program's and the test suites' own sources in Release (empty: the build type's)")
# The glue is also compiled in batches of files (CMake's unity build), which shares the
# parsing and the instantiation of the headers every file includes (json, Boost, gtest):
# see apps/CMakeLists.txt and tests/CMakeLists.txt. The libraries are never batched: what
# a compiler inlines across the files of one batch could change the bits of the engine's
# arithmetic (FMA contraction), and their files are compiled one by one as before.
# Clean Release build of this tree (glue already at -O1), 2 cores, the fidelity study
# beside at nice 19: compile time summed 533 → 469 s, 314 → 289 s wall (the -O1 figures
# above are an earlier tree's).
option(TBMDEM_GLUE_UNITY_BUILD "Compile the tbm program and the test suites in batches of files (unity build)" ON)
add_library(tbmdem_glue_flags INTERFACE)
if(TBMDEM_GLUE_OPTIMIZATION)
  target_compile_options(tbmdem_glue_flags INTERFACE $<$<CONFIG:Release>:${TBMDEM_GLUE_OPTIMIZATION}>)
endif()
# The sanitizer tree (scripts/test.sh) compiles the test suites' own sources unoptimized:
# instrumenting them at -O1 took a third longer, and their run time is the libraries'
# (clean sanitizer tree: 513 → 397 s summed, 292 → 229 s wall; its suites 113 → 104 s).
# Unoptimized, a suite's object keeps out-of-line copies of the inline engine and Eigen
# functions it uses, which the linker may also hand to the libraries' calls: the same
# arithmetic (GCC contracts no FMA at -O0 or -O1), and it is the sanitizer tree only.
if(TBMDEM_SANITIZE)
  target_compile_options(tbmdem_glue_flags INTERFACE -O0)
endif()

include(cmake/PrecompiledHeaders.cmake)

add_subdirectory(models)
add_subdirectory(solver)
add_subdirectory(optimizer)
foreach(library tbmdem_models tbmdem_engine tbmdem_laws tbmdem_solver tbmdem_distributed tbmdem_studies
                tbmdem_calibration tbmdem_design)
  if(TARGET ${library})  # never batched (the glue's comment above), even with -DCMAKE_UNITY_BUILD=ON
    set_target_properties(${library} PROPERTIES UNITY_BUILD OFF)
  endif()
endforeach()
# The sanitizer tree (scripts/test.sh) runs the libraries' suites only; the `tbm`
# program and the suites that drive it are built and run in the Release tree.
if(NOT TBMDEM_SANITIZE)
  add_subdirectory(apps)
endif()

if(TBMDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# ---- install and package config: find_package(tbmdem) in another project ----
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(EXPORT tbmdemTargets NAMESPACE tbmdem:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tbmdem)
configure_package_config_file(cmake/tbmdemConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tbmdemConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tbmdem)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tbmdemConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tbmdemConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/tbmdemConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tbmdem)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/data)
  install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tbmdem)
endif()
