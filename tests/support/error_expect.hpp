// Test support: run code that must fail with a phong::Error and get its message, so that tests
// can assert the exact user-facing text (`FILE:LINE: what is wrong`) and the exit code.
#pragma once

#include <phong/error.hpp>

#include <gtest/gtest.h>

#include <string>

namespace phong::testing {

// Runs `f`; EXPECTs that it throws phong::Error with `code`; returns the message ("" if none).
template <class F> std::string errorMessage(F&& f, ExitCode code) {
    try {
        f();
    } catch (const Error& e) {
        EXPECT_EQ(int(e.code()), int(code)) << e.what();
        return e.what();
    }
    ADD_FAILURE() << "no phong::Error was thrown";
    return {};
}

} // namespace phong::testing
