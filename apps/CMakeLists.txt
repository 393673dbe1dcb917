# apps/: the tbm program, a thin shell over the libraries.
add_executable(tbm
  tbm/main.cpp
  tbm/bench_command.cpp
)
target_link_libraries(tbm PRIVATE tbmdem::solver tbmdem::models Boost::program_options nlohmann_json::nlohmann_json
                      tbmdem_build_flags)
install(TARGETS tbm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
