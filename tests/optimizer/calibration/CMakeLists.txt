# Calibration: unit tests without simulations (sanitizer build too), and the lab
# tests that run small specimens (Release only, "no-sanitizer").
tbmdem_add_test_executable(calibration_tests
  SOURCES calibration_targets_test.cpp micro_parameters_test.cpp material_file_test.cpp shipped_materials_test.cpp
  LIBS tbmdem::calibration LABELS "calibration")
tbmdem_add_test_executable(calibration_lab_tests
  SOURCES recovery_test.cpp objective_determinism_test.cpp calibrate_command_test.cpp shipped_material_regression_test.cpp
  LIBS tbmdem::calibration nlohmann_json::nlohmann_json LABELS "calibration;no-sanitizer")
