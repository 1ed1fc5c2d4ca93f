// The tests' one text edit: a model or study text with one passage replaced, the test
// failing where the passage is not there (a fixture that no longer says what it edits).
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace ankle::test {

inline std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

}  // namespace ankle::test
