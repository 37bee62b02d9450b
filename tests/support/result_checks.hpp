#pragma once
// Reading a base::Result in a test: the message of a failure the test
// expects (failing the test when there is none), or whatever it says.
#include <doctest/doctest.h>

#include <string>

#include "versor/base/result.hpp"

namespace versor::test {

/// The message of a Result the test expects to fail; the test fails when it succeeded.
template <class T>
std::string failureOf(const base::Result<T>& result) {
    REQUIRE_FALSE(result.ok());
    return result.error().message;
}

/// The message of a failure, or "" on success: for REQUIRE_MESSAGE.
template <class T>
std::string messageOf(const base::Result<T>& result) {
    return result ? std::string() : result.error().message;
}

}  // namespace versor::test
