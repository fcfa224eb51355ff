#pragma once

namespace starbench::app {

// The whole program: parses the command line, builds the bench through the composition
// root, and runs the workstation window or the headless measurement. Returns the exit code.
int runApplication(int argc, char **argv);

} // namespace starbench::app
