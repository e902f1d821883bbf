# The .deb end to end (label `packaging`): cpack in this build tree, `dpkg-deb -x` into a scratch
# root, the desktop validators, and the installed binary run from a folder outside the trees.
keyswarm_add_test(test_package
    SOURCES test_package.cpp
    LIBS Qt6::Gui
    ENVIRONMENT "KEYSWARM_CPACK=${CMAKE_CPACK_COMMAND};KEYSWARM_VERSION=${PROJECT_VERSION}"
    TIMEOUT 900)
add_dependencies(test_package keyswarm)
set_tests_properties(test_package PROPERTIES LABELS packaging)

# The user guide (docs/) against the binary: --help blocks, example documents, links.
keyswarm_add_test(test_user_guide
    SOURCES test_user_guide.cpp
    LIBS Qt6::Core
    ENVIRONMENT "KEYSWARM_EXE=$<TARGET_FILE:keyswarm>"
    TIMEOUT 300)
add_dependencies(test_user_guide keyswarm)
set_tests_properties(test_user_guide PROPERTIES LABELS "packaging;docs")

# The libraries' boundaries in the sources: private headers and the one-way dependencies.
keyswarm_add_test(test_source_layout SOURCES test_source_layout.cpp LIBS Qt6::Core)
set_tests_properties(test_source_layout PROPERTIES LABELS packaging)
