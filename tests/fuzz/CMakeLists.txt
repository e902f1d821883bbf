# Issue 13's bounded fuzz stage: structure-aware mutations of the examples, in-process and through
# the binary, under a fixed time budget (label `fuzz`, run by plain `ctest`).
keyswarm_add_test(test_fuzz
    SOURCES test_fuzz.cpp
    LIBS ks::core Qt6::Gui
    ENVIRONMENT "KEYSWARM_EXE=$<TARGET_FILE:keyswarm>"
    TIMEOUT 240)
target_include_directories(test_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
add_dependencies(test_fuzz keyswarm)
