#pragma once

#include <gtest/gtest.h>
#include <stdexcept>
#include <string>

namespace starbench::testing_support {

// Expects `call` to throw std::invalid_argument whose message mentions `needle`: bad
// input must be refused with a message that names what was wrong.
inline void expectInvalid(auto call, const std::string &needle)
{
    try {
        call();
        ADD_FAILURE() << "expected std::invalid_argument mentioning '" << needle << "'";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

} // namespace starbench::testing_support
