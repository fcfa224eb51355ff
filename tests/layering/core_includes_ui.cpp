// Must not compile: core may not see the ui layer (see tests/CMakeLists.txt).
#include "ui/mainwindow/main_window.h"
