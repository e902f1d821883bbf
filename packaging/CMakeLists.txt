# Install layout and the .deb (CPack). Desktop integration files live beside this file.
