#include "wizard/bundled_models.hpp"

#include <algorithm>
#include <cstdlib>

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

}  // namespace pdk::wizard
