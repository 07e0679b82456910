#pragma once
// Reading `path` throws analysis::InputError naming the file and containing `reason`.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "analysis/io/read_particles.hpp"

namespace testing_support {

inline void expect_input_error(const std::string& path, const std::string& reason,
                               const analysis::ReadOptions& opt = {}) {
  try {
    analysis::read_particles(path, opt);
    ADD_FAILURE() << path << ": no exception, expected '" << reason << "'";
  } catch (const analysis::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(msg.find(std::filesystem::path(path).filename().string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(reason), std::string::npos) << "expected '" << reason << "' in: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": wrong exception type: " << e.what();
  }
}

}  // namespace testing_support
