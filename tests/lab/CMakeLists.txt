# Virtual laboratory scenes: many specimen runs, seconds each in Release. They run
# in the Release suite only ("no-sanitizer"); solver_tests holds one small lab run
# that the sanitizer build covers.
file(GLOB LAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
tbmdem_add_test_executable(lab_tests SOURCES ${LAB_TEST_SOURCES} LIBS tbmdem::solver nlohmann_json::nlohmann_json
                           LABELS "lab;no-sanitizer")
