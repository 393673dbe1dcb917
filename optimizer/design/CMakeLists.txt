# optimizer/design/: the design study — one objective SE(S, p) at a fidelity (CFM or
# DEM), the on-disk evaluation cache, batches on TBB, sweeps and the NLopt search.
include(GNUInstallDirs)
find_package(NLopt CONFIG REQUIRED)
if(TARGET NLopt::nlopt)
  set(TBMDEM_NLOPT_TARGET NLopt::nlopt)
else()
  set(TBMDEM_NLOPT_TARGET NLopt::nlopt_cxx)  # Debian's libnlopt-cxx-dev names it so
endif()
add_library(tbmdem_design
  src/fidelity.cpp
  src/objective.cpp
  src/run_identity_json.cpp
  src/evaluation_cache.cpp
  src/evaluation_batch.cpp
  src/design_search.cpp
  src/sweep.cpp
  src/distributed_runner.cpp
)
add_library(tbmdem::design ALIAS tbmdem_design)
set_target_properties(tbmdem_design PROPERTIES EXPORT_NAME design OUTPUT_NAME tbmdem_design)
target_include_directories(tbmdem_design PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# nlohmann_json is header-only and used only inside src/: no dependency for consumers.
target_link_libraries(tbmdem_design PUBLIC tbmdem::solver tbmdem::models tbmdem::distributed TBB::tbb
                      PRIVATE ${TBMDEM_NLOPT_TARGET} $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                              $<BUILD_INTERFACE:tbmdem_build_flags>)
# The code version in every cache key: a new release never reuses an old result.
target_compile_definitions(tbmdem_design PRIVATE TBMDEM_VERSION="${PROJECT_VERSION}")

install(TARGETS tbmdem_design EXPORT tbmdemTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
