# Stability at the extremes and the fidelity studies. stability_tests:
# engine scenes and the study table, seconds in Release, small enough for the
# sanitizer build. stability_cut_tests: cutting and lab scenes at the ends of their
# inputs and tbm study end to end, Release only ("no-sanitizer").
tbmdem_add_test_executable(stability_tests
                           SOURCES time_step_limit_test.cpp material_extremes_test.cpp tiny_scene_test.cpp
                                   fidelity_table_test.cpp
                           LIBS tbmdem::studies LABELS "stability")
tbmdem_add_test_executable(stability_cut_tests SOURCES cutting_extremes_test.cpp study_command_test.cpp
                                   fidelity_resume_test.cpp
                           LIBS tbmdem::studies nlohmann_json::nlohmann_json LABELS "stability;no-sanitizer")
