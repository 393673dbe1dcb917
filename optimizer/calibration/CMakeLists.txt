# optimizer/calibration/: Ceres fits a DEM material's micro-parameters to a rock's
# UCS, BTS, E and ν, measured with the solver's virtual laboratory.
find_package(Ceres REQUIRED)
add_library(tbmdem_calibration
  src/calibration_targets.cpp
  src/micro_parameters.cpp
  src/lab_objective.cpp
  src/calibration.cpp
  src/material_file.cpp
)
add_library(tbmdem::calibration ALIAS tbmdem_calibration)
set_target_properties(tbmdem_calibration PROPERTIES EXPORT_NAME calibration OUTPUT_NAME tbmdem_calibration)
target_include_directories(tbmdem_calibration PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tbmdem_calibration PUBLIC tbmdem::solver tbmdem::models tbmdem::distributed TBB::tbb
                      PRIVATE Ceres::ceres $<BUILD_INTERFACE:tbmdem_build_flags>)

include(GNUInstallDirs)
install(TARGETS tbmdem_calibration EXPORT tbmdemTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
