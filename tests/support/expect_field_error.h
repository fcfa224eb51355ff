#pragma once

#include "core/json/json_error.h"

#include <gtest/gtest.h>
#include <string>

namespace starbench::testing_support {

// The parts of core/json's one error shape "SOURCE: PATH: expected EXPECTED, got GOT".
struct FieldErrorParts {
    std::string source;
    std::string path;
    std::string expected;
    std::string got;
};

// Expects `call` to throw json::JsonFieldError with exactly these parts: a reader's
// refusal names the file, the key's full path, what it takes and what was there.
inline void expectFieldError(auto call, const FieldErrorParts &want)
{
    try {
        call();
        ADD_FAILURE() << "expected a json::JsonFieldError at " << want.source << ": " << want.path;
    } catch (const json::JsonFieldError &e) {
        EXPECT_EQ(e.source(), want.source) << e.what();
        EXPECT_EQ(e.path(), want.path) << e.what();
        EXPECT_EQ(e.expected(), want.expected) << e.what();
        EXPECT_EQ(e.got(), want.got) << e.what();
    }
}

} // namespace starbench::testing_support
