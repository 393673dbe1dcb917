file(GLOB MODELS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM MODELS_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/commands_test.cpp)
tbmdem_add_test_executable(models_tests SOURCES ${MODELS_TEST_SOURCES}
                           LIBS tbmdem::models nlohmann_json::nlohmann_json)
# The commands end to end (they run the `tbm` program): Release tree only.
tbmdem_add_test_executable(models_command_tests SOURCES commands_test.cpp
                           LIBS tbmdem::models nlohmann_json::nlohmann_json LABELS "no-sanitizer")
