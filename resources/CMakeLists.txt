# Install rules for what users get beside the binary. The examples and shaders are also compiled
# into the binary as Qt resources (core/document, ui/sources.cmake), so nothing at run time needs
# these copies: the examples are installed for users to open and copy, the icons for the desktop.
# The shaders are not installed: only the compiled-in copies are ever read.
# The scripts that generated example assets stay in the source tree.
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/keyswarm/examples
    PATTERN ".gitkeep" EXCLUDE
    PATTERN "*.py" EXCLUDE)

# The application icon under the id of the desktop entry (packaging/CMakeLists.txt), in the hicolor
# theme: the SVG for any size, and PNGs rendered from it (icons/render_pngs.sh) for the shells and
# software centres that want bitmaps.
set(keyswarm_icon_name "org.keyswarm.Keyswarm")
install(FILES icons/keyswarm.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
    RENAME ${keyswarm_icon_name}.svg)
foreach(size 16 22 24 32 48 64 128 256 512)
    install(FILES icons/keyswarm-${size}.png
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
        RENAME ${keyswarm_icon_name}.png)
endforeach()
