// starbench-simd: the simulated instruments over Modbus TCP (docs/MODBUS.md) and the
// simulated star sensor over the star-sensor protocol (docs/SENSOR_PROTOCOL.md).
#include "app/simd/simd.h"

#include <iostream>

int main(int argc, char **argv)
{
    return starbench::simd::runSimd(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
