# `import keyswarm` (issue 27): Python unittests run with Debian's /usr/bin/python3 against the
# module the build puts in build/python/, and the examples of docs/python.md run as written.
if(NOT KEYSWARM_PYTHON_MODULE)
    return()
endif()

set(keyswarm_python_env
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
    "KEYSWARM_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "KEYSWARM_EXE=$<TARGET_FILE:keyswarm>"
    "QT_QPA_PLATFORM=offscreen")

add_custom_target(keyswarm_python_tests DEPENDS keyswarm_python keyswarm)

add_test(NAME test_python_module
    COMMAND ${Python3_EXECUTABLE} -m unittest -v test_python_module
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME test_python_docs
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_examples.py ${PROJECT_SOURCE_DIR}/docs/python.md)
add_test(NAME test_cli_wedge
    COMMAND ${Python3_EXECUTABLE} -m unittest -v test_cli_wedge
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME test_farm_wedge
    COMMAND ${Python3_EXECUTABLE} -m unittest -v test_farm_wedge
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_python_module test_python_docs test_cli_wedge test_farm_wedge PROPERTIES
    LABELS python TIMEOUT 600 ENVIRONMENT "${keyswarm_python_env}")
