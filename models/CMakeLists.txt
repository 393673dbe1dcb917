# models/: value types, validation and the analytic engineering models. No DEM here.
add_library(tbmdem_models
  src/validation.cpp
)
add_library(tbmdem::models ALIAS tbmdem_models)
set_target_properties(tbmdem_models PROPERTIES EXPORT_NAME models OUTPUT_NAME tbmdem_models)
target_include_directories(tbmdem_models PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tbmdem_models PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:tbmdem_build_flags>)
target_compile_features(tbmdem_models PUBLIC cxx_std_20)

include(GNUInstallDirs)
install(TARGETS tbmdem_models EXPORT tbmdemTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
