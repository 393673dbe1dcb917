# Hostile input: `tbm` run as a careless or a hostile user would (negative counts, outputs
# at devices, links and folders, a full or closed standard output, damaged or foreign
# checkpoints). Each case asserts the exit code, a sentence naming the flag or the file,
# and that no file was created, changed or removed. The program is run: Release only.
tbmdem_add_test_executable(robustness_tests
  SOURCES hostile_input_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS "no-sanitizer")
