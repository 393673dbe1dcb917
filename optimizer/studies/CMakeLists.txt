# optimizer/studies/: speed against accuracy: the fidelity tables of the cut and of the
# virtual laboratory (one knob at a time against a reference, with seed scatter),
# their saved runs and resume (tbmdem::studies; tbm study).
add_library(tbmdem_studies
  src/fidelity_table.cpp
  src/cutting_fidelity_study.cpp
  src/lab_fidelity_study.cpp
  src/study_runs.cpp
)
add_library(tbmdem::studies ALIAS tbmdem_studies)
set_target_properties(tbmdem_studies PROPERTIES EXPORT_NAME studies OUTPUT_NAME tbmdem_studies)
target_include_directories(tbmdem_studies PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# nlohmann_json (header-only): study_runs.hpp speaks JSON; in-tree users only, as in design/.
target_link_libraries(tbmdem_studies PUBLIC tbmdem::solver tbmdem::models TBB::tbb $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                      PRIVATE $<BUILD_INTERFACE:tbmdem_build_flags>)
tbmdem_precompile(tbmdem_studies)

include(GNUInstallDirs)
install(TARGETS tbmdem_studies EXPORT tbmdemTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
