#include "wizard/model_import.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include <QDomDocument>

#include "engine/core/text.hpp"
#include "engine/io/atomic_file.hpp"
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

/// The <mesh> elements of a URDF that the URDF spec makes meshes: those in the geometry of a
/// link's <visual> or <collision>. Extension blocks (<gazebo>, <transmission>, ...) name files
/// too (plugins, materials) and are left alone.
std::vector<QDomElement> linkMeshes(const QDomDocument& doc) {
  std::vector<QDomElement> out;
  const QDomElement robot = doc.documentElement();
  for (auto link = robot.firstChildElement("link"); !link.isNull();
       link = link.nextSiblingElement("link"))
    for (const char* kind : {"visual", "collision"})
      for (auto element = link.firstChildElement(kind); !element.isNull();
           element = element.nextSiblingElement(kind)) {
        const auto mesh = element.firstChildElement("geometry").firstChildElement("mesh");
        if (!mesh.isNull() && mesh.hasAttribute("filename")) out.push_back(mesh);
      }
  return out;
}

Result<QDomDocument> parseXml(const std::string& text, const fs::path& file) {
  QDomDocument doc;
  QString message;
  int line = 0, column = 0;
  if (!doc.setContent(QByteArray::fromStdString(text), &message, &line, &column))
    return fail(ErrorCode::FormatError, formatText("%s is not valid XML (line %d: %s)",
                                                   file.string().c_str(), line,
                                                   message.toStdString().c_str()));
  return doc;
}

/// Where a mesh named `uri` goes inside the URDF's folder: plain relative names keep their
/// place, package://NAME/rest goes to meshes/NAME/rest (the package layout, so that equal file
/// names in different folders stay apart), other names to meshes/ under a unique name.
std::string archiveName(const std::string& uri) {
  if (isPlainRelative(uri)) return uri;
  if (uri.starts_with("package://")) {
    const std::string rest = uri.substr(10);
    if (isPlainRelative(rest)) return "meshes/" + rest;
  }
  return {};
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
  auto doc = parseXml(*text, source);
  if (!doc) return std::unexpected(doc.error());

  const fs::path destDir = dataDir / folder / source.stem();
  std::map<std::string, std::string> copied;  // URDF name -> name inside destDir
  for (auto mesh : linkMeshes(*doc)) {
    const std::string uri = mesh.attribute("filename").toStdString();
    if (!copied.contains(uri)) {
      auto resolved = robot::resolveMeshUri(uri, source.parent_path(), options.packages);
      if (!resolved) return std::unexpected(resolved.error());
      std::string name = archiveName(uri);
      fs::path dest;
      if (name.empty()) {
        auto unique = copyUnique(*resolved, destDir / "meshes" / resolved->filename());
        if (!unique) return std::unexpected(unique.error());
        dest = *unique;
      } else {
        dest = destDir / name;
        std::error_code ec;
        fs::create_directories(dest.parent_path(), ec);
        if (!fs::exists(dest)) fs::copy_file(*resolved, dest, ec);
        if (ec) return fail(ErrorCode::InvalidInput, "cannot copy the robot mesh " +
                                                         resolved->string() + ": " + ec.message());
      }
      copied[uri] = fs::relative(dest, destDir).generic_string();
    }
    mesh.setAttribute("filename", QString::fromStdString(copied[uri]));
  }
  std::error_code ec;
  fs::create_directories(destDir, ec);
  const fs::path urdf = destDir / source.filename();
  const QByteArray bytes = doc->toByteArray(2);
  if (auto written = io::writeTextAtomic(urdf, std::string(bytes.constData(), static_cast<std::size_t>(bytes.size())));
      !written)
    return std::unexpected(written.error());
  return fs::relative(urdf, dataDir).generic_string();
}

std::vector<std::string> urdfMeshFiles(const fs::path& dataDir, const std::string& urdf) {
  std::vector<std::string> out;
  auto text = readText(dataDir / urdf);
  if (!text) return out;
  auto doc = parseXml(*text, dataDir / urdf);
  if (!doc) return out;
  const fs::path urdfDir = (dataDir / urdf).parent_path();
  for (const auto& mesh : linkMeshes(*doc)) {
    const std::string uri = mesh.attribute("filename").toStdString();
    if (!isPlainRelative(uri)) continue;
    const fs::path file = urdfDir / uri;
    if (fs::is_regular_file(file)) out.push_back(fs::relative(file, dataDir).generic_string());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace pdk::wizard
