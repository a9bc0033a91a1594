#include "engine/io/pcd_header.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace pdk::io {

namespace {

constexpr std::size_t kMaxHeaderLines = 64;
constexpr std::size_t kMaxLineLength = 64 * 1024;

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool isCount(const std::string& s, long long& value) {
  if (s.empty() || s.size() > 12) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  value = std::stoll(s);
  return true;
}

}  // namespace

Status checkPcdHeader(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(ErrorCode::InvalidInput, "cannot open '" + path.string() + "' for reading");
  auto bad = [&](const std::string& why) {
    return fail(ErrorCode::FormatError, "'" + path.string() + "' is not a valid PCD file: " + why +
                                            "; re-export it as PCD v0.7");
  };
  std::map<std::string, std::vector<std::string>> header;
  bool sawData = false;
  std::string line;
  for (std::size_t n = 0; n < kMaxHeaderLines && !sawData; ++n) {
    line.clear();
    char c;
    while (in.get(c) && c != '\n') {
      line.push_back(c);
      if (line.size() > kMaxLineLength) return bad("a header line is too long");
    }
    if (!in && line.empty()) break;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    auto w = words(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string key = w[0];
    w.erase(w.begin());
    if (key == "DATA") sawData = true;
    header[key] = w;
  }
  if (!sawData) return bad("no DATA line in its header");
  for (const char* key : {"FIELDS", "SIZE", "TYPE", "WIDTH"})
    if (!header.contains(key) || header[key].empty())
      return bad(std::string("no ") + key + " line");
  const auto& fields = header["FIELDS"];
  const auto& sizes = header["SIZE"];
  const auto& types = header["TYPE"];
  if (sizes.size() != fields.size() || types.size() != fields.size())
    return bad(std::to_string(fields.size()) + " FIELDS but " + std::to_string(sizes.size()) +
               " SIZE and " + std::to_string(types.size()) + " TYPE entries");
  if (header.contains("COUNT") && header["COUNT"].size() != fields.size())
    return bad("COUNT has " + std::to_string(header["COUNT"].size()) + " entries for " +
               std::to_string(fields.size()) + " fields");
  for (std::size_t i = 0; i < fields.size(); ++i) {
    long long size = 0;
    if (!isCount(sizes[i], size) || (size != 1 && size != 2 && size != 4 && size != 8))
      return bad("field '" + fields[i] + "' has size '" + sizes[i] + "' (1, 2, 4 or 8)");
    const std::string& t = types[i];
    if (t != "I" && t != "U" && t != "F")
      return bad("field '" + fields[i] + "' has type '" + t + "' (I, U or F)");
    if (t == "F" && size != 4 && size != 8)
      return bad("float field '" + fields[i] + "' must have size 4 or 8");
    long long count = 1;
    if (header.contains("COUNT") && (!isCount(header["COUNT"][i], count) || count < 1))
      return bad("field '" + fields[i] + "' has count '" + header["COUNT"][i] + "'");
  }
  long long width = 0, height = 1, points = 0;
  if (!isCount(header["WIDTH"][0], width))
    return bad("WIDTH '" + header["WIDTH"][0] + "' is not a count");
  if (header.contains("HEIGHT") &&
      (header["HEIGHT"].empty() || !isCount(header["HEIGHT"][0], height)))
    return bad("HEIGHT is not a count");
  if (header.contains("POINTS")) {
    if (header["POINTS"].empty() || !isCount(header["POINTS"][0], points))
      return bad("POINTS is not a count");
    if (points != width * height)
      return bad("POINTS " + std::to_string(points) + " is not WIDTH x HEIGHT " +
                 std::to_string(width) + " x " + std::to_string(height));
  }
  const auto& data = header["DATA"];
  if (data.empty() || (data[0] != "ascii" && data[0] != "binary" && data[0] != "binary_compressed"))
    return bad("DATA must be ascii, binary or binary_compressed");
  return {};
}

Result<std::optional<Pose>> readPcdViewpoint(const std::filesystem::path& path, double toMetres) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(ErrorCode::InvalidInput, "cannot open '" + path.string() + "' for reading");
  std::string line;
  for (std::size_t n = 0; n < kMaxHeaderLines && std::getline(in, line); ++n) {
    if (line.size() > kMaxLineLength) break;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto w = words(line);
    if (w.empty()) continue;
    if (w[0] == "DATA") break;
    if (w[0] != "VIEWPOINT") continue;
    double v[7];
    bool ok = w.size() == 8;
    for (std::size_t i = 0; ok && i < 7; ++i) {
      try {
        v[i] = std::stod(w[i + 1]);
      } catch (...) {
        ok = false;
      }
      ok = ok && std::isfinite(v[i]);
    }
    const Eigen::Quaterniond q(ok ? v[3] : 1, ok ? v[4] : 0, ok ? v[5] : 0, ok ? v[6] : 0);
    if (!ok || std::abs(q.norm() - 1) > 1e-3)
      return fail(ErrorCode::FormatError,
                  "'" + path.string() + "' has a VIEWPOINT line that is not 'tx ty tz qw qx qy qz' "
                  "with a unit quaternion: '" + line + "'; fix it or give the sensor with --viewpoint");
    const bool isDefault = v[0] == 0 && v[1] == 0 && v[2] == 0 && q.w() == 1 && q.x() == 0 &&
                           q.y() == 0 && q.z() == 0;
    if (isDefault) return std::optional<Pose>{};
    Pose p = Pose::Identity();
    p.linear() = q.normalized().toRotationMatrix();
    p.translation() = Eigen::Vector3d(v[0], v[1], v[2]) * toMetres;
    return std::optional<Pose>{p};
  }
  return std::optional<Pose>{};
}

}  // namespace pdk::io
