# Examples, icons and shaders: compiled into the binary as Qt resources by the targets that use
# them, and installed for users under share/keyswarm.
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/keyswarm/examples)
