// Must not compile: core may not see a device backend (see tests/CMakeLists.txt).
#include "hal/sim/sim_world.h"
