#include "wizard/bundled_models.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include <QCoreApplication>

namespace pdk::wizard {
namespace fs = std::filesystem;

std::vector<fs::path> bundledModelDirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("PDK_MODELS_DIR"); env && *env) dirs.emplace_back(env);
  const fs::path exe = QCoreApplication::applicationDirPath().toStdString();
  dirs.push_back(exe / ".." / "share" / "pickingdk" / "models");
#ifdef PDK_SOURCE_DIR
  dirs.push_back(fs::path(PDK_SOURCE_DIR) / "resources" / "cells" / "demo" / "models");
#endif
  std::vector<fs::path> existing;
  for (const auto& d : dirs) {
    std::error_code ec;
    if (fs::is_directory(d, ec)) existing.push_back(fs::weakly_canonical(d, ec));
  }
  return existing;
}

std::vector<fs::path> bundledModels(const std::string& kind) {
  std::vector<fs::path> out;
  for (const auto& dir : bundledModelDirs()) {
    std::error_code ec;
    if (!fs::is_directory(dir / kind, ec)) continue;
    for (const auto& e : fs::recursive_directory_iterator(dir / kind, ec)) {
      if (!e.is_regular_file()) continue;
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      const bool urdf = ext == ".urdf";
      const bool cad = ext == ".stl" || ext == ".obj" || ext == ".dae" || ext == ".ply";
      if ((kind == "robot" && urdf) || (kind != "robot" && cad && e.path().parent_path() == dir / kind))
        out.push_back(e.path());
    }
    if (!out.empty()) break;  // the first folder that has this kind wins
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

std::vector<fs::path> existingDirs(const std::vector<fs::path>& dirs) {
  std::vector<fs::path> existing;
  for (const auto& d : dirs) {
    std::error_code ec;
    if (fs::is_directory(d, ec)) existing.push_back(fs::weakly_canonical(d, ec));
  }
  return existing;
}

}  // namespace

std::vector<fs::path> bundledToolDirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("PDK_TOOLS_DIR"); env && *env) dirs.emplace_back(env);
  const fs::path exe = QCoreApplication::applicationDirPath().toStdString();
  dirs.push_back(exe / ".." / "share" / "pickingdk" / "tools");
#ifdef PDK_SOURCE_DIR
  dirs.push_back(fs::path(PDK_SOURCE_DIR) / "resources" / "tools");
#endif
  return existingDirs(dirs);
}

std::vector<BundledTool> bundledTools() {
  std::vector<BundledTool> out;
  for (const auto& dir : bundledToolDirs()) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (!e.is_regular_file() || e.path().extension() != ".json") continue;
      std::ifstream in(e.path());
      auto tool = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
      if (!tool.is_object() || !tool.contains("mesh") || !tool["mesh"].is_string()) continue;
      const fs::path name = tool["mesh"].get<std::string>();
      std::vector<fs::path> candidates = {dir / name};
      for (const auto& models : bundledModelDirs()) candidates.push_back(models / "tool" / name);
      for (const auto& c : candidates) {
        if (fs::is_regular_file(c, ec)) {
          out.push_back({e.path().stem().string(), tool, fs::weakly_canonical(c, ec)});
          break;
        }
      }
    }
    if (!out.empty()) break;  // the first folder that has tools wins
  }
  std::sort(out.begin(), out.end(),
            [](const BundledTool& a, const BundledTool& b) { return a.id < b.id; });
  return out;
}

}  // namespace pdk::wizard
