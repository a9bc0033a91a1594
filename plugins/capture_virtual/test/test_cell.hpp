#pragma once
// The demo cell the tests run in, read from resources/cells/demo.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/cell/cell_json.hpp"

namespace pdk::capture_virtual::test {

inline std::filesystem::path demoDir() {
  return std::filesystem::path(PDK_SOURCE_DIR) / "resources" / "cells" / "demo";
}

inline cell::Cell demoCell() {
  std::ifstream in(demoDir() / "cell.json");
  auto cell = cell::cellFromJson(nlohmann::json::parse(in));
  EXPECT_TRUE(cell.has_value()) << (cell ? "" : cell.error().describe());
  return cell.value_or(cell::Cell{});
}

}  // namespace pdk::capture_virtual::test
