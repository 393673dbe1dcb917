file(GLOB MODELS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
tbmdem_add_test_executable(models_tests SOURCES ${MODELS_TEST_SOURCES}
                           LIBS tbmdem::models nlohmann_json::nlohmann_json)
