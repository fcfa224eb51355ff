# Files the application carries: compiled-in resources and the desktop integration.
add_library(starbench_resources STATIC)
set_target_properties(starbench_resources PROPERTIES POSITION_INDEPENDENT_CODE ON)
qt_add_resources(starbench_resources "starbench"
  PREFIX "/"
  FILES icons/starbench.svg)
target_link_libraries(starbench_resources PRIVATE Qt6::Core)

install(FILES starbench.desktop DESTINATION share/applications)
install(FILES icons/starbench.svg DESTINATION share/icons/hicolor/scalable/apps)
