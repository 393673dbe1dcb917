# models/: value types, validation and the analytic engineering models. No DEM here.
include(GNUInstallDirs)
add_library(tbmdem_models
  src/validation.cpp
  src/rock.cpp
  src/dem_material.cpp
  src/atomic_write.cpp
  src/disc_cutter.cpp
  src/machine.cpp
  src/cutting_geometry.cpp
  src/csm_model.cpp
  src/specific_energy.cpp
  src/cutter_loads.cpp
  src/cutterhead_layout.cpp
  src/tbm_sizing.cpp
  src/preset_files.cpp
  src/data_files.cpp
)
add_library(tbmdem::models ALIAS tbmdem_models)
set_target_properties(tbmdem_models PROPERTIES EXPORT_NAME models OUTPUT_NAME tbmdem_models)
target_include_directories(tbmdem_models PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tbmdem_models PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:tbmdem_build_flags>)
target_compile_features(tbmdem_models PUBLIC cxx_std_20)

# TOML: toml++ is used header-only inside src/preset_files.cpp (it defines
# TOML_HEADER_ONLY), so only its headers are needed and the installed library
# depends on nothing beyond Eigen.
set_property(SOURCE src/preset_files.cpp APPEND PROPERTY INCLUDE_DIRECTORIES
             $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
# Where the shipped presets are found (data_files.hpp): the source tree, then the install.
set_property(SOURCE src/data_files.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             TBMDEM_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
             TBMDEM_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/tbmdem")

install(TARGETS tbmdem_models EXPORT tbmdemTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
