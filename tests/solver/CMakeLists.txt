file(GLOB SOLVER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
tbmdem_add_test_executable(solver_tests SOURCES ${SOLVER_TEST_SOURCES} LIBS tbmdem::solver)
# Private engine headers (critical time step, random) are tested directly.
target_include_directories(solver_tests PRIVATE ${PROJECT_SOURCE_DIR}/solver/engine/src)
