# Pinned physics (golden values): small cases of every law and scene type whose results
# must stay bitwise what golden_values.json holds. Release tree only: the sanitizer
# tree's flags give other bits.
tbmdem_add_test_executable(golden_tests SOURCES golden_values_test.cpp
                           LIBS tbmdem::solver nlohmann_json::nlohmann_json LABELS "golden;no-sanitizer")
