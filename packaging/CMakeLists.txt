# Desktop integration (installed under GNUInstallDirs) and the .deb (CPack).
# The binary, examples and icons install from app/ and resources/; this file adds what makes them a
# desktop application, then describes the package. `cpack -G DEB` in the build tree builds it.

# The application id names the .desktop entry, the AppStream component and the installed icon, so a
# desktop shell can match a running window to all three (the editor should call
# QGuiApplication::setDesktopFileName with it). resources/CMakeLists.txt installs the icon under it.
set(KEYSWARM_APP_ID "org.keyswarm.Keyswarm")

install(FILES desktop/${KEYSWARM_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES desktop/${KEYSWARM_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES desktop/${KEYSWARM_APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
    RENAME ${KEYSWARM_APP_ID}.xml)

# The Blender add-on that imports a `render --ply` cache (docs/blender.md). Blender
# does not look here: users install it from this folder (Edit > Preferences > Add-ons > Install).
install(FILES blender/keyswarm_cache.py DESTINATION ${CMAKE_INSTALL_DATADIR}/keyswarm/blender)

# The licence in Debian's machine-readable copyright format (the MIT licence of LICENSE, which
# Debian calls Expat), where Debian policy puts it.
# (CMAKE_INSTALL_DOCDIR would be doc/Keyswarm, after the project name; the package is keyswarm.)
install(FILES copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/keyswarm)
# The user guide (docs/: its pages, pictures and example documents, not the scripts that made the
# pictures) beside it: the editor's Help > User Guide opens share/doc/keyswarm/README.md.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/keyswarm
    FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "*.keyswarm" PATTERN "*.svg")

# The .deb. dpkg's triggers (shared-mime-info, desktop-file-utils, hicolor-icon-theme) refresh the
# MIME, desktop and icon caches when the files above land, so there are no maintainer scripts.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "keyswarm")
set(CPACK_PACKAGE_VENDOR "The Keyswarm developers")
set(CPACK_PACKAGE_CONTACT "Keyswarm maintainers <maintainers@keyswarm.invalid>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "keyframed particle effects: smoke and sand that form shapes")
set(CPACK_PACKAGE_DESCRIPTION
    "Keyswarm is an authoring tool for keyframed particle effects: smoke that forms letters, sand
that becomes a shape, an image that dissolves and reforms. Particles move under real physics and
still arrive exactly on their keyframed targets (Dingle and Keyser 2005). Targets come from drawn
polygons, text in any installed font, SVG files and images.

The package holds the editor, the headless 'keyswarm render' command line for render machines,
example scenes in /usr/share/keyswarm/examples, and a Blender add-on that imports the particle
cache, in /usr/share/keyswarm/blender.")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
# The shared libraries the binary links (Qt6, libstdc++, libGL, ...) come from dpkg-shlibdeps. CGAL
# and Eigen are header-only, so there is no runtime package for them. Listed by hand is what is
# loaded at run time and so invisible to dpkg-shlibdeps: the Qt platform plugins (xcb for the editor,
# offscreen for headless commands; both ship in libqt6gui6 on Debian 12), the SVG image and icon
# plugins (libqt6svg6) and the font that headless text rendering falls back to. The Python module
# (/usr/lib/python3/dist-packages/keyswarm.*.so) is built for Debian 12's python3 3.11 and NumPy.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6gui6, libqt6svg6, fonts-dejavu-core")
if(KEYSWARM_PYTHON_MODULE)
    string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
endif()
# ffmpeg encodes preview videos (--video); wayland and the extra image formats (TIFF, WebP) are for
# the editor and the image importer.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, qt6-wayland, qt6-image-formats-plugins")
# Blender runs the add-on in /usr/share/keyswarm/blender.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "blender")

include(CPack)
