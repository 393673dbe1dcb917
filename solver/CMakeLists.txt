# solver/: the DEM engine and what runs on it. Three libraries, each depending only on
# the one before it, so that the engine cannot include a law or a scene:
#   engine/  tbmdem::engine  the step loop (Simulation), particles, pair list, neighbour
#                            search, critical time step, checkpoint archive, and the
#                            interfaces a contact law and a boundary implement
#   laws/    tbmdem::laws    the contact laws, one file pair each, and their registry
#                            (law_registry: make_contact_law, register_contact_law)
#   tools/, scenes/, io/     tbmdem::solver: the disc cutter and the Brazilian jaws; the
#                            packings, specimens, lab tests, cutting block, linear cutting
#                            test, indentation, presets and benchmark scene; VTK output
# Uses models (validation, file formats), Eigen and oneTBB; knows nothing of optimizers.
include(GNUInstallDirs)

# tbmdem_solver_library(NAME EXPORT_NAME ROOMS rooms... SOURCES files... LINKS targets...)
function(tbmdem_solver_library name export_name)
  cmake_parse_arguments(L "" "" "ROOMS;SOURCES;LINKS" ${ARGN})
  add_library(${name} ${L_SOURCES})
  add_library(tbmdem::${export_name} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name} OUTPUT_NAME ${name})
  foreach(room ${L_ROOMS})
    target_include_directories(${name} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${room}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    install(DIRECTORY ${room}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endforeach()
  target_link_libraries(${name} PUBLIC ${L_LINKS} PRIVATE $<BUILD_INTERFACE:tbmdem_build_flags>)
  tbmdem_precompile(${name})
  install(TARGETS ${name} EXPORT tbmdemTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

tbmdem_solver_library(tbmdem_engine engine ROOMS engine
  SOURCES
    engine/src/particles.cpp
    engine/src/contact_law.cpp
    engine/src/pair_list.cpp
    engine/src/boundary.cpp
    engine/src/neighbour_search.cpp
    engine/src/critical_time_step.cpp
    engine/src/simulation.cpp
    engine/src/simulation_checkpoint.cpp
    engine/src/cpu_time.cpp
    engine/src/run_identity.cpp
  LINKS tbmdem::models TBB::tbb Eigen3::Eigen)

tbmdem_solver_library(tbmdem_laws laws ROOMS laws
  SOURCES
    laws/src/law_registry.cpp
    laws/src/law_parameters.cpp
    laws/src/coulomb_contact.cpp
    laws/src/viscous_damping.cpp
    laws/src/elastic_brittle_bond.cpp
    laws/src/mohr_coulomb_bond.cpp
    laws/src/parallel_bond.cpp
    laws/src/flat_joint_interface.cpp
    laws/src/flat_joint.cpp
    laws/src/frictional_contact.cpp
  LINKS tbmdem::engine)

tbmdem_solver_library(tbmdem_solver solver ROOMS tools scenes io
  SOURCES
    tools/src/curved_jaw.cpp
    tools/src/disc_cutter_profile.cpp
    tools/src/disc_cutter_tool.cpp
    scenes/src/container.cpp
    scenes/src/packing.cpp
    scenes/src/benchmark_scene.cpp
    scenes/src/specimen.cpp
    scenes/src/platen_loading.cpp
    scenes/src/uniaxial_compression.cpp
    scenes/src/brazilian_disc.cpp
    scenes/src/triaxial_compression.cpp
    scenes/src/diametral_compression.cpp
    scenes/src/material.cpp
    scenes/src/lab_properties.cpp
    scenes/src/cutting_block.cpp
    scenes/src/linear_cutting.cpp
    scenes/src/linear_cutting_identity.cpp
    scenes/src/disc_indentation.cpp
    scenes/src/cutting_presets.cpp
    scenes/src/cutting_speed.cpp
    io/src/vtk_output.cpp
  LINKS tbmdem::laws)
# The Brazilian jaws' header is private to tbmdem_solver and used by the platen loading.
target_include_directories(tbmdem_solver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tools/src)
