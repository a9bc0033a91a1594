#include "engine/io/cloud_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <optional>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include "engine/io/atomic_file.hpp"
#include "engine/io/pcd_header.hpp"

namespace pdk::io {

namespace fs = std::filesystem;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
/// A stored normal further than this from unit length is renormalised.
constexpr float kUnitTolerance = 1e-5f;

/// Silences PCL's console while our readers and writers run: they report every problem as a
/// typed error, and PCL's own lines (e.g. about the camera element of PLY files it wrote itself)
/// would only be noise. Nested and concurrent guards restore the level once the last one ends.
class QuietPcl {
 public:
  QuietPcl() {
    std::lock_guard lock(mutex());
    if (depth()++ == 0) {
      saved() = pcl::console::getVerbosityLevel();
      pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    }
  }
  ~QuietPcl() {
    std::lock_guard lock(mutex());
    if (--depth() == 0) pcl::console::setVerbosityLevel(saved());
  }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static int& depth() {
    static int d = 0;
    return d;
  }
  static pcl::console::VERBOSITY_LEVEL& saved() {
    static pcl::console::VERBOSITY_LEVEL level = pcl::console::L_INFO;
    return level;
  }
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& cloud,
                                    std::initializer_list<const char*> names) {
  for (const char* name : names)
    for (const auto& f : cloud.fields)
      if (f.name == name) return &f;
  return nullptr;
}

std::size_t fieldSize(std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8:
    case pcl::PCLPointField::UINT8:
      return 1;
    case pcl::PCLPointField::INT16:
    case pcl::PCLPointField::UINT16:
      return 2;
    case pcl::PCLPointField::INT32:
    case pcl::PCLPointField::UINT32:
    case pcl::PCLPointField::FLOAT32:
      return 4;
    case pcl::PCLPointField::INT64:
    case pcl::PCLPointField::UINT64:
    case pcl::PCLPointField::FLOAT64:
      return 8;
    default:
      return 0;
  }
}

template <class T>
double load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

/// Reads one scalar of any PCL type; floats keep their exact bits (no detour through double
/// changes a float value, NaN included).
float readScalar(const std::uint8_t* p, std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::FLOAT32: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case pcl::PCLPointField::FLOAT64:
      return static_cast<float>(load<double>(p));
    case pcl::PCLPointField::INT8:
      return static_cast<float>(load<std::int8_t>(p));
    case pcl::PCLPointField::UINT8:
      return static_cast<float>(load<std::uint8_t>(p));
    case pcl::PCLPointField::INT16:
      return static_cast<float>(load<std::int16_t>(p));
    case pcl::PCLPointField::UINT16:
      return static_cast<float>(load<std::uint16_t>(p));
    case pcl::PCLPointField::INT32:
      return static_cast<float>(load<std::int32_t>(p));
    case pcl::PCLPointField::UINT32:
      return static_cast<float>(load<std::uint32_t>(p));
    case pcl::PCLPointField::INT64:
      return static_cast<float>(load<std::int64_t>(p));
    case pcl::PCLPointField::UINT64:
      return static_cast<float>(load<std::uint64_t>(p));
    default:
      return kNaN;
  }
}

/// Integer intensities are scaled to [0, 1] by their type's range; floats are kept as stored.
float intensityScale(std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::UINT8:
      return 1.0f / 255.0f;
    case pcl::PCLPointField::UINT16:
      return 1.0f / 65535.0f;
    default:
      return 1.0f;
  }
}

Status checkFields(const pcl::PCLPointCloud2& blob, const fs::path& path) {
  for (const auto& f : blob.fields) {
    const std::size_t size = fieldSize(f.datatype);
    if (size == 0)
      return fail(ErrorCode::FormatError,
                  "'" + path.string() + "': field '" + f.name + "' has an unknown data type");
    if (f.offset + size * std::max<std::uint32_t>(f.count, 1) > blob.point_step)
      return fail(ErrorCode::FormatError,
                  "'" + path.string() + "': field '" + f.name + "' lies outside the point record");
  }
  const std::size_t points = std::size_t(blob.width) * blob.height;
  if (points > 0 && (blob.row_step < blob.point_step * blob.width ||
                     blob.data.size() < std::size_t(blob.row_step) * blob.height))
    return fail(ErrorCode::FormatError, "'" + path.string() + "' holds fewer bytes than its " +
                                            std::to_string(points) + " points need (truncated?)");
  return {};
}

/// Renormalises normals that are not of unit length; zero or non-finite ones become NaN.
/// Returns false when no usable normal is left and at least one was stored as zero.
bool cleanNormals(std::vector<Eigen::Vector3f>& normals) {
  bool anyUsable = false, anyZero = false;
  for (auto& n : normals) {
    const float squared = n.squaredNorm();
    if (!n.allFinite() || squared == 0.0f) {
      anyZero = anyZero || squared == 0.0f;
      n.setConstant(kNaN);
      continue;
    }
    const float length = std::sqrt(squared);
    if (std::abs(length - 1.0f) > kUnitTolerance) n /= length;
    anyUsable = true;
  }
  return anyUsable || !anyZero;
}

Result<PointCloud> fromBlob(const pcl::PCLPointCloud2& blob, const fs::path& path,
                            const CloudReadOptions& options) {
  if (auto status = checkFields(blob, path); !status) return std::unexpected(status.error());
  const auto* fx = findField(blob, {"x"});
  const auto* fy = findField(blob, {"y"});
  const auto* fz = findField(blob, {"z"});
  if (!fx || !fy || !fz)
    return fail(ErrorCode::FormatError,
                "'" + path.string() + "' has no x, y, z fields: it is not a point cloud");
  const auto* nx = findField(blob, {"normal_x", "nx"});
  const auto* ny = findField(blob, {"normal_y", "ny"});
  const auto* nz = findField(blob, {"normal_z", "nz"});
  const bool hasNormals = nx && ny && nz;
  const auto* fi = findField(blob, {"intensity", "scalar_intensity"});

  PointCloud cloud;
  cloud.width = blob.width;
  cloud.height = blob.height;
  const std::size_t count = cloud.width * cloud.height;
  if (cloud.height <= 1) {
    cloud.width = count;
    cloud.height = count == 0 ? 0 : 1;
  }
  cloud.points.resize(count);
  if (hasNormals) cloud.normals.resize(count);
  if (fi) cloud.intensity.resize(count);

  const float scale = options.unit == LengthUnit::Millimetres ? 0.001f : 1.0f;
  const float iScale = fi ? intensityScale(fi->datatype) : 1.0f;
  std::size_t index = 0;
  for (std::size_t row = 0; row < blob.height; ++row) {
    for (std::size_t col = 0; col < blob.width; ++col, ++index) {
      const std::uint8_t* p = blob.data.data() + row * blob.row_step + col * blob.point_step;
      Eigen::Vector3f v(readScalar(p + fx->offset, fx->datatype),
                        readScalar(p + fy->offset, fy->datatype),
                        readScalar(p + fz->offset, fz->datatype));
      if (scale != 1.0f) v *= scale;
      cloud.points[index] = v;
      if (hasNormals)
        cloud.normals[index] = {readScalar(p + nx->offset, nx->datatype),
                                readScalar(p + ny->offset, ny->datatype),
                                readScalar(p + nz->offset, nz->datatype)};
      if (fi) cloud.intensity[index] = readScalar(p + fi->offset, fi->datatype) * iScale;
    }
  }
  if (hasNormals && !cleanNormals(cloud.normals)) cloud.normals.clear();
  return cloud;
}

Result<pcl::PCLPointCloud2> toBlob(const PointCloud& cloud, const fs::path& path,
                                   const CloudWriteOptions& options) {
  std::size_t width = cloud.width, height = cloud.height;
  if (width == 0 && height == 0) {
    width = cloud.size();
    height = 1;
  }
  if (height == 0) height = 1;
  if (width * height != cloud.size())
    return fail(ErrorCode::InvalidInput, "cannot write '" + path.string() + "': the cloud's size " +
                                             std::to_string(width) + " x " +
                                             std::to_string(height) + " does not match its " +
                                             std::to_string(cloud.size()) + " points");
  if (!cloud.normals.empty() && !cloud.hasNormals())
    return fail(ErrorCode::InvalidInput,
                "cannot write '" + path.string() +
                    "': the cloud has a different number of normals and points");
  if (!cloud.intensity.empty() && !cloud.hasIntensity())
    return fail(ErrorCode::InvalidInput,
                "cannot write '" + path.string() +
                    "': the cloud has a different number of intensities and points");

  pcl::PCLPointCloud2 blob;
  std::vector<std::string> names{"x", "y", "z"};
  if (cloud.hasNormals()) names.insert(names.end(), {"normal_x", "normal_y", "normal_z"});
  if (cloud.hasIntensity()) names.push_back("intensity");
  for (std::size_t i = 0; i < names.size(); ++i) {
    pcl::PCLPointField f;
    f.name = names[i];
    f.offset = static_cast<std::uint32_t>(4 * i);
    f.datatype = pcl::PCLPointField::FLOAT32;
    f.count = 1;
    blob.fields.push_back(f);
  }
  blob.width = static_cast<std::uint32_t>(width);
  blob.height = static_cast<std::uint32_t>(height);
  blob.point_step = static_cast<std::uint32_t>(4 * names.size());
  blob.row_step = blob.point_step * blob.width;
  blob.is_bigendian = false;
  blob.data.resize(std::size_t(blob.row_step) * blob.height);

  const float scale = options.unit == LengthUnit::Millimetres ? 1000.0f : 1.0f;
  bool dense = true;
  std::uint8_t* out = blob.data.data();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    float values[7];
    std::size_t n = 0;
    Eigen::Vector3f p = cloud.points[i];
    dense = dense && p.allFinite();
    if (scale != 1.0f) p *= scale;
    values[n++] = p.x();
    values[n++] = p.y();
    values[n++] = p.z();
    if (cloud.hasNormals()) {
      const auto& q = cloud.normals[i];
      values[n++] = q.x();
      values[n++] = q.y();
      values[n++] = q.z();
    }
    if (cloud.hasIntensity()) values[n++] = cloud.intensity[i];
    std::memcpy(out, values, 4 * n);
    out += 4 * n;
  }
  blob.is_dense = dense;
  return blob;
}

Status checkReadable(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    return fail(ErrorCode::NotFound, "cloud file '" + path.string() + "' does not exist");
  if (!fs::is_regular_file(path, ec))
    return fail(ErrorCode::InvalidInput, "'" + path.string() + "' is not a file");
  if (fs::file_size(path, ec) == 0)
    return fail(ErrorCode::FormatError, "cloud file '" + path.string() + "' is empty");
  return {};
}

std::string extensionOf(const fs::path& path) { return lower(path.extension().string()); }

}  // namespace

Result<LengthUnit> lengthUnitFromString(const std::string& text) {
  const auto t = lower(text);
  if (t == "m" || t == "metre" || t == "metres" || t == "meter" || t == "meters")
    return LengthUnit::Metres;
  if (t == "mm" || t == "millimetre" || t == "millimetres" || t == "millimeter" ||
      t == "millimeters")
    return LengthUnit::Millimetres;
  return fail(ErrorCode::InvalidParameter,
              "unknown length unit '" + text + "': use \"m\" (metres) or \"mm\" (millimetres)");
}

/// Reads `path` with one of PCL's readers (PCDReader, PLYReader) into a cloud; `format` and
/// `remedy` go into the error a reader failure gives.
template <class Reader>
Result<PointCloud> readWith(const fs::path& path, const CloudReadOptions& options,
                            const std::string& format, const std::string& remedy) {
  pcl::PCLPointCloud2 blob;
  try {
    QuietPcl quiet;
    Reader reader;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0;
    const int rc = reader.read(path.string(), blob, origin, orientation, version);
    if (rc < 0)
      return fail(ErrorCode::FormatError,
                  "'" + path.string() + "' is not a readable " + format +
                      " file (malformed header or truncated data); " + remedy);
  } catch (const std::exception& e) {
    return fail(ErrorCode::FormatError,
                "'" + path.string() + "' is not a readable " + format + " file: " + e.what());
  }
  return fromBlob(blob, path, options);
}

Result<PointCloud> readPcd(const fs::path& path, const CloudReadOptions& options) {
  if (auto status = checkReadable(path); !status) return std::unexpected(status.error());
  if (auto status = checkPcdHeader(path); !status) return std::unexpected(status.error());
  return readWith<pcl::PCDReader>(path, options, "PCD", "re-record or re-export it");
}

Result<PointCloud> readPly(const fs::path& path, const CloudReadOptions& options) {
  if (auto status = checkReadable(path); !status) return std::unexpected(status.error());
  return readWith<pcl::PLYReader>(path, options, "PLY", "re-export it");
}

Result<PointCloud> readCloud(const fs::path& path, const CloudReadOptions& options) {
  const auto ext = extensionOf(path);
  if (ext == ".pcd") return readPcd(path, options);
  if (ext == ".ply") return readPly(path, options);
  return fail(ErrorCode::Unsupported,
              "cannot read '" + path.string() + "': point clouds are read from .pcd or .ply files");
}

Status writePcd(const fs::path& path, const PointCloud& cloud, const CloudWriteOptions& options) {
  auto blob = toBlob(cloud, path, options);
  if (!blob) return std::unexpected(blob.error());
  return writeAtomic(path, [&](const fs::path& temp) -> Status {
    try {
      QuietPcl quiet;
      pcl::PCDWriter writer;
      const Eigen::Vector4f origin = Eigen::Vector4f::Zero();
      const Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
      int rc = 0;
      switch (options.pcd) {
        case PcdEncoding::Ascii:
          rc = writer.writeASCII(temp.string(), *blob, origin, orientation, 9);
          break;
        case PcdEncoding::Binary:
          rc = writer.writeBinary(temp.string(), *blob, origin, orientation);
          break;
        case PcdEncoding::BinaryCompressed:
          rc = writer.writeBinaryCompressed(temp.string(), *blob, origin, orientation);
          break;
      }
      if (rc < 0) return fail(ErrorCode::InvalidInput, "writing '" + path.string() + "' failed");
    } catch (const std::exception& e) {
      return fail(ErrorCode::InvalidInput, "writing '" + path.string() + "' failed: " + e.what());
    }
    return {};
  });
}

Status writePly(const fs::path& path, const PointCloud& cloud, const CloudWriteOptions& options) {
  auto blob = toBlob(cloud, path, options);
  if (!blob) return std::unexpected(blob.error());
  return writeAtomic(path, [&](const fs::path& temp) -> Status {
    try {
      QuietPcl quiet;
      pcl::PLYWriter writer;
      const Eigen::Vector4f origin = Eigen::Vector4f::Zero();
      const Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
      const int rc = options.ply == PlyEncoding::Ascii
                         ? writer.writeASCII(temp.string(), *blob, origin, orientation, 9, true)
                         : writer.writeBinary(temp.string(), *blob, origin, orientation, true);
      if (rc < 0) return fail(ErrorCode::InvalidInput, "writing '" + path.string() + "' failed");
    } catch (const std::exception& e) {
      return fail(ErrorCode::InvalidInput, "writing '" + path.string() + "' failed: " + e.what());
    }
    return {};
  });
}

Status writeCloud(const fs::path& path, const PointCloud& cloud, const CloudWriteOptions& options) {
  const auto ext = extensionOf(path);
  if (ext == ".pcd") return writePcd(path, cloud, options);
  if (ext == ".ply") return writePly(path, cloud, options);
  return fail(ErrorCode::Unsupported, "cannot write '" + path.string() +
                                          "': point clouds are written as .pcd or .ply files");
}

}  // namespace pdk::io
