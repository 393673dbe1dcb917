# apps/: the tbm program, a thin shell over the libraries. Every tbm/*.cpp is part
# of it; a command registers itself (command.hpp).
file(GLOB TBM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tbm/*.cpp)
add_executable(tbm ${TBM_SOURCES})
target_link_libraries(tbm PRIVATE tbmdem::solver tbmdem::models Boost::program_options nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus tbmdem_build_flags tbmdem_glue_flags)
# The optimizer's parts, each when it exists (tbm calibrate; tbm sweep/optimize/design/report).
foreach(part distributed studies calibration design)
  if(TARGET tbmdem::${part})
    target_link_libraries(tbm PRIVATE tbmdem::${part})
  endif()
endforeach()
tbmdem_precompile(tbm JSON PROGRAM_OPTIONS)
set_target_properties(tbm PROPERTIES UNITY_BUILD "${TBMDEM_GLUE_UNITY_BUILD}")  # CMakeLists.txt: the glue
include(GNUInstallDirs)
install(TARGETS tbm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
