# optimizer/distributed/: independent evaluations (sweep cases, calibration
# perturbations, study settings) spread over MPI ranks. Built with MPI when
# TBMDEM_WITH_MPI is on (the default when OpenMPI is found); without it the same
# interface runs every case in this process, so callers never branch on MPI.
include(GNUInstallDirs)
find_package(MPI COMPONENTS CXX QUIET)
option(TBMDEM_WITH_MPI "spread sweeps, calibrations and studies over MPI ranks" ${MPI_CXX_FOUND})
if(TBMDEM_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "TBMDEM_WITH_MPI is on but no MPI C++ library was found (Debian: libopenmpi-dev)")
endif()

add_library(tbmdem_distributed src/rank_group.cpp src/case_distribution.cpp)
add_library(tbmdem::distributed ALIAS tbmdem_distributed)
set_target_properties(tbmdem_distributed PROPERTIES EXPORT_NAME distributed OUTPUT_NAME tbmdem_distributed)
target_include_directories(tbmdem_distributed PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tbmdem_distributed PRIVATE $<BUILD_INTERFACE:tbmdem_build_flags>)
target_compile_features(tbmdem_distributed PUBLIC cxx_std_20)
if(TBMDEM_WITH_MPI)
  target_link_libraries(tbmdem_distributed PRIVATE MPI::MPI_CXX)
  target_compile_definitions(tbmdem_distributed PRIVATE TBMDEM_WITH_MPI=1)
  message(STATUS "tbmdem: MPI on (${MPI_CXX_LIBRARY_VERSION_STRING})")
else()
  message(STATUS "tbmdem: MPI off (every case runs in one process)")
endif()

install(TARGETS tbmdem_distributed EXPORT tbmdemTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
