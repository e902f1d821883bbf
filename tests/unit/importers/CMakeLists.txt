# Text and SVG import need QtGui's font database / QtSvg, so these run a QGuiApplication
# (offscreen platform) instead of the GUI-less main of the other unit tests.
keyswarm_add_test(test_text_shape SOURCES test_text_shape.cpp LIBS ks::core Qt6::Gui)
keyswarm_add_test(test_svg_shape SOURCES test_svg_shape.cpp LIBS ks::core Qt6::Gui Qt6::Svg)
keyswarm_add_test(test_image_targets SOURCES test_image_targets.cpp LIBS ks::core Qt6::Gui)
