file(GLOB SOLVER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
tbmdem_add_test_executable(solver_tests SOURCES ${SOLVER_TEST_SOURCES} LIBS tbmdem::solver)
# The checkpoint archive's format is private to the engine; its suite tests it directly.
target_include_directories(solver_tests PRIVATE ${PROJECT_SOURCE_DIR}/solver/engine/src)
