// Test helper: f() must throw mhs::input_error with a one-line message holding every fragment.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <initializer_list>
#include <string>

#include "mhs/common/input_error.hpp"

inline void expect_input_error(const std::function<void()>& f,
                               std::initializer_list<std::string> fragments) {
  try {
    f();
    ADD_FAILURE() << "no error; expected " << *fragments.begin();
  } catch (const mhs::input_error& e) {
    const std::string what = e.what();
    for (const auto& fragment : fragments)
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "error must be one line: " << what;
  }
}
