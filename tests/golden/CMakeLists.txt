# Golden images: the bundled examples rendered at chosen frames and compared with the PNGs under
# tests/golden/<example>/ within a tolerance. KEYSWARM_REGENERATE_GOLDEN=1 rewrites them:
#   KEYSWARM_REGENERATE_GOLDEN=1 ctest --test-dir build -R test_golden
keyswarm_add_test(test_golden SOURCES test_golden.cpp LIBS ks::core Qt6::Gui TIMEOUT 600)
target_compile_definitions(test_golden PRIVATE KEYSWARM_GOLDEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
