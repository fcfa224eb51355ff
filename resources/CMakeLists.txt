# Files the application carries: the desktop integration here; app/CMakeLists.txt
# compiles the icon into the program as a Qt resource.
install(FILES starbench.desktop DESTINATION share/applications)
install(FILES icons/starbench.svg DESTINATION share/icons/hicolor/scalable/apps)
