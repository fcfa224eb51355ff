#pragma once

// Helpers of the star-sensor protocol tests that run without simd.
#include "hal/remote/remote_star_sensor.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace starbench::hal::remote {

using Bytes = std::vector<std::uint8_t>;

inline RemoteSensorConfig linkTo(int port)
{
    RemoteSensorConfig c;
    c.host = "127.0.0.1";
    c.port = port;
    return c;
}

// EXPECT_CONTAINS(text, part): `text` has `part` in it.
inline testing::AssertionResult assertContains(const char *text_expr, const char *, const std::string &text,
                                               const std::string &part)
{
    if (text.find(part) != std::string::npos)
        return testing::AssertionSuccess();
    return testing::AssertionFailure() << text_expr << " is \"" << text << "\", which lacks \"" << part << "\"";
}
#define EXPECT_CONTAINS(text, part) EXPECT_PRED_FORMAT2(::starbench::hal::remote::assertContains, text, part)

} // namespace starbench::hal::remote
