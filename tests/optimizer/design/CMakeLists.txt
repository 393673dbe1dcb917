# The design study: the search, the sizing at its optimum and the commands on the
# CFM (fast, every build) and, in design_dem_tests, the cache and the batch layer on
# tiny DEM cuts (seconds each, Release only).
tbmdem_add_test_executable(design_tests
  SOURCES design_search_test.cpp
  LIBS tbmdem::design nlohmann_json::nlohmann_json)
# The commands end to end (they run the `tbm` program): Release tree only.
tbmdem_add_test_executable(design_command_tests
  SOURCES design_commands_test.cpp
  LIBS tbmdem::design nlohmann_json::nlohmann_json
  LABELS "no-sanitizer")
tbmdem_add_test_executable(design_dem_tests
  SOURCES evaluation_cache_test.cpp
  LIBS tbmdem::design nlohmann_json::nlohmann_json
  LABELS "no-sanitizer")
