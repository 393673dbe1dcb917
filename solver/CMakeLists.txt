# solver/: the DEM engine. Uses models (validation), Eigen and oneTBB; knows nothing
# of optimizers.
add_library(tbmdem_solver
  src/particles.cpp
  src/pair_list.cpp
  src/contact_laws.cpp
  src/boundary.cpp
  src/curved_jaw.cpp
  src/disc_cutter_profile.cpp
  src/disc_cutter_tool.cpp
  src/vtk_output.cpp
  src/neighbour_search.cpp
  src/critical_time_step.cpp
  src/simulation.cpp
  src/simulation_checkpoint.cpp
  src/container.cpp
  src/packing.cpp
  src/benchmark_scene.cpp
  src/specimen.cpp
  src/platen_loading.cpp
  src/uniaxial_compression_test.cpp
  src/brazilian_test.cpp
  src/triaxial_test.cpp
  src/diametral_compression.cpp
  src/material.cpp
  src/lab_properties.cpp
  src/cutting_block.cpp
  src/linear_cutting_test.cpp
  src/disc_indentation.cpp
  src/cutting_presets.cpp
  src/cutting_speed.cpp
  src/cpu_time.cpp
  src/fidelity_table.cpp
  src/cutting_fidelity_study.cpp
  src/lab_fidelity_study.cpp
)
add_library(tbmdem::solver ALIAS tbmdem_solver)
set_target_properties(tbmdem_solver PROPERTIES EXPORT_NAME solver OUTPUT_NAME tbmdem_solver)
target_include_directories(tbmdem_solver PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tbmdem_solver PUBLIC tbmdem::models TBB::tbb Eigen3::Eigen
                      PRIVATE $<BUILD_INTERFACE:tbmdem_build_flags>)
tbmdem_precompile(tbmdem_solver)

include(GNUInstallDirs)
install(TARGETS tbmdem_solver EXPORT tbmdemTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
