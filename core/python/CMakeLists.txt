# `import keyswarm`: pybind11 bindings over ks::core, built against Debian's /usr/bin/python3 and
# NumPy into build/python/ (so PYTHONPATH=build/python works from a source build). See
# docs/python.md and core/README.md ("python").
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG HINTS /usr/lib/cmake/pybind11)
# A sanitized module cannot be loaded by an unsanitized interpreter.
if(KEYSWARM_SANITIZE)
    set(KEYSWARM_PYTHON_MODULE OFF CACHE INTERNAL "")
    return()
endif()
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
    message(STATUS "keyswarm Python module: not built (needs python3-dev, python3-numpy, pybind11-dev)")
    set(KEYSWARM_PYTHON_MODULE OFF CACHE INTERNAL "")
    return()
endif()
set(KEYSWARM_PYTHON_MODULE ON CACHE INTERNAL "")

pybind11_add_module(keyswarm_python MODULE NO_EXTRAS
    module.cpp
    py_convert.h py_convert.cpp
    py_document.h py_document.cpp
    py_simulation.h py_simulation.cpp
)
target_link_libraries(keyswarm_python PRIVATE ks::core Python3::NumPy ks::options)
# The engine's static libraries are position-independent (core/CMakeLists.txt); their symbols stay
# inside the module.
target_link_options(keyswarm_python PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(keyswarm_python PROPERTIES
    OUTPUT_NAME keyswarm
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
    CXX_VISIBILITY_PRESET hidden)
# The type stubs beside the module, so editors pointed at build/python complete names.
configure_file(keyswarm.pyi ${PROJECT_BINARY_DIR}/python/keyswarm.pyi COPYONLY)

# The .deb: where Debian's python3 finds modules (/usr/lib/python3/dist-packages).
install(TARGETS keyswarm_python LIBRARY DESTINATION lib/python3/dist-packages)
install(FILES keyswarm.pyi DESTINATION lib/python3/dist-packages)
