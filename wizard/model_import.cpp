#include "wizard/model_import.hpp"

#include <fstream>
#include <regex>
#include <sstream>

#include "engine/robot/urdf_loader.hpp"

namespace pdk::wizard {
namespace fs = std::filesystem;
namespace {

Result<std::string> readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail(ErrorCode::NotFound, "cannot read " + file.string());
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

bool sameContent(const fs::path& a, const fs::path& b) {
  if (fs::file_size(a) != fs::file_size(b)) return false;
  auto ta = readText(a), tb = readText(b);
  return ta && tb && *ta == *tb;
}

/// Copies `source` to `dest`, or to dest with "_2", "_3"... before the extension when a
/// different file already has that name. Returns the path used.
Result<fs::path> copyUnique(const fs::path& source, fs::path dest) {
  std::error_code ec;
  fs::create_directories(dest.parent_path(), ec);
  if (ec) return fail(ErrorCode::InvalidInput, "cannot create " + dest.parent_path().string() +
                                                   ": " + ec.message());
  const fs::path stem = dest.stem(), ext = dest.extension();
  for (int n = 2; fs::exists(dest); ++n) {
    if (sameContent(source, dest)) return dest;
    dest = dest.parent_path() / (stem.string() + "_" + std::to_string(n) + ext.string());
  }
  fs::copy_file(source, dest, ec);
  if (ec) return fail(ErrorCode::InvalidInput,
                      "cannot copy " + source.string() + " into the archive: " + ec.message());
  return dest;
}

bool isPlainRelative(const std::string& uri) {
  if (uri.find("://") != std::string::npos) return false;
  const fs::path p(uri);
  if (p.is_absolute()) return false;
  for (const auto& part : p)
    if (part == "..") return false;
  return true;
}

const std::regex& meshAttribute() {
  static const std::regex re(R"(filename\s*=\s*"([^"]+)\")");
  return re;
}

}  // namespace

Result<std::string> importMeshFile(const fs::path& source, const fs::path& dataDir,
                                   const std::string& folder) {
  if (!fs::is_regular_file(source))
    return fail(ErrorCode::NotFound, "the file " + source.string() + " does not exist");
  auto dest = copyUnique(source, dataDir / folder / source.filename());
  if (!dest) return std::unexpected(dest.error());
  return fs::relative(*dest, dataDir).generic_string();
}

Result<std::string> importUrdfFile(const fs::path& source, const fs::path& dataDir,
                                   const std::string& folder) {
  auto text = readText(source);
  if (!text) return fail(ErrorCode::NotFound, "the URDF " + source.string() + " does not exist");
  // Parse it first: a file that is not a robot is refused before anything is copied.
  robot::UrdfOptions options;
  options.packages.searchDirs = robot::packageSearchDirsFromEnvironment();
  auto description = robot::parseUrdf(*text, source.parent_path(), options);
  if (!description) return std::unexpected(description.error());

  const fs::path destDir = dataDir / folder / source.stem();
  std::string rewritten;
  std::string rest = *text;
  std::smatch m;
  while (std::regex_search(rest, m, meshAttribute())) {
    const std::string uri = m[1].str();
    auto resolved = robot::resolveMeshUri(uri, source.parent_path(), options.packages);
    if (!resolved) return std::unexpected(resolved.error());
    const std::string relative =
        isPlainRelative(uri) ? uri : "meshes/" + resolved->filename().string();
    std::error_code ec;
    fs::create_directories((destDir / relative).parent_path(), ec);
    if (!fs::exists(destDir / relative)) fs::copy_file(*resolved, destDir / relative, ec);
    if (ec) return fail(ErrorCode::InvalidInput, "cannot copy the robot mesh " +
                                                     resolved->string() + ": " + ec.message());
    rewritten += m.prefix().str() + "filename=\"" + relative + "\"";
    rest = m.suffix().str();
  }
  rewritten += rest;
  std::error_code ec;
  fs::create_directories(destDir, ec);
  std::ofstream out(destDir / source.filename(), std::ios::binary);
  out << rewritten;
  if (!out) return fail(ErrorCode::InvalidInput, "cannot write the URDF into the archive folder");
  return fs::relative(destDir / source.filename(), dataDir).generic_string();
}

std::vector<std::string> urdfMeshFiles(const fs::path& dataDir, const std::string& urdf) {
  std::vector<std::string> out;
  auto text = readText(dataDir / urdf);
  if (!text) return out;
  const fs::path urdfDir = (dataDir / urdf).parent_path();
  for (std::sregex_iterator it(text->begin(), text->end(), meshAttribute()), end; it != end; ++it) {
    const std::string uri = (*it)[1].str();
    if (!isPlainRelative(uri)) continue;
    const fs::path file = urdfDir / uri;
    if (fs::is_regular_file(file)) out.push_back(fs::relative(file, dataDir).generic_string());
  }
  return out;
}

}  // namespace pdk::wizard
