#include "engine/io/image_io.hpp"

#include <cmath>
#include <cstring>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "engine/io/atomic_file.hpp"

namespace pdk::io {

namespace fs = std::filesystem;

namespace {

std::string formatName(PixelFormat f) {
  switch (f) {
    case PixelFormat::Gray8:
      return "Gray8";
    case PixelFormat::Rgb8:
      return "Rgb8";
    case PixelFormat::Gray16:
      return "Gray16";
    case PixelFormat::Depth32F:
      return "Depth32F";
  }
  return "unknown";
}

Status checkImage(const Image& image) {
  if (image.width == 0 || image.height == 0)
    return fail(ErrorCode::InvalidInput, "cannot write an empty image");
  if (image.data.size() != image.width * image.height * bytesPerPixel(image.format))
    return fail(ErrorCode::InvalidInput,
                "the image's data does not match its size " + std::to_string(image.width) + " x " +
                    std::to_string(image.height) + " " + formatName(image.format));
  return {};
}

/// A Mat viewing (not owning) an image's pixels; colour images are swapped to OpenCV's BGR.
cv::Mat toMat(const Image& image) {
  const int rows = static_cast<int>(image.height), cols = static_cast<int>(image.width);
  auto* data = const_cast<std::uint8_t*>(image.data.data());
  switch (image.format) {
    case PixelFormat::Gray8:
      return cv::Mat(rows, cols, CV_8UC1, data);
    case PixelFormat::Gray16:
      return cv::Mat(rows, cols, CV_16UC1, data);
    case PixelFormat::Depth32F:
      return cv::Mat(rows, cols, CV_32FC1, data);
    case PixelFormat::Rgb8: {
      cv::Mat bgr(rows, cols, CV_8UC3);
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
          const std::uint8_t* s = data + (std::size_t(r) * cols + c) * 3;
          bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(s[2], s[1], s[0]);
        }
      return bgr;
    }
  }
  return {};
}

Image fromMat(const cv::Mat& mat, PixelFormat format) {
  Image image =
      Image::zeros(static_cast<std::size_t>(mat.cols), static_cast<std::size_t>(mat.rows), format);
  const std::size_t rowBytes = image.width * bytesPerPixel(format);
  for (int r = 0; r < mat.rows; ++r)
    std::memcpy(image.data.data() + std::size_t(r) * rowBytes, mat.ptr(r), rowBytes);
  return image;
}

Result<std::vector<std::uint8_t>> encode(const Image& image, const std::string& ext) {
  try {
    std::vector<std::uint8_t> bytes;
    const std::vector<int> params =
        ext == ".png" ? std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, 3} : std::vector<int>{};
    if (!cv::imencode(ext, toMat(image), bytes, params))
      return fail(ErrorCode::Internal,
                  "encoding a " + formatName(image.format) + " image as " + ext + " failed");
    return bytes;
  } catch (const cv::Exception& e) {
    return fail(ErrorCode::Internal, "encoding an image as " + ext + " failed: " + e.what());
  }
}

Result<cv::Mat> decode(const std::vector<std::uint8_t>& bytes, const std::string& what) {
  if (bytes.empty()) return fail(ErrorCode::FormatError, what + " is empty");
  try {
    cv::Mat mat = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    if (mat.empty())
      return fail(ErrorCode::FormatError,
                  what + " is not a readable image (truncated or corrupt?)");
    return mat;
  } catch (const cv::Exception& e) {
    return fail(ErrorCode::FormatError, what + " is not a readable image: " + e.what());
  }
}

Result<Image> readFile(const fs::path& path) {
  auto bytes = readBytes(path);
  if (!bytes) return std::unexpected(bytes.error());
  return decodePng(*bytes, "'" + path.string() + "'");
}

}  // namespace

Result<std::vector<std::uint8_t>> encodePng(const Image& image) {
  if (auto status = checkImage(image); !status) return std::unexpected(status.error());
  if (image.format == PixelFormat::Depth32F)
    return fail(ErrorCode::InvalidInput,
                "a Depth32F image cannot be stored as PNG as it is: convert it with depthToPng16 "
                "(0.1 mm units) or store it as a float TIFF");
  return encode(image, ".png");
}

Result<Image> decodePng(const std::vector<std::uint8_t>& bytes, const std::string& what) {
  auto mat = decode(bytes, what);
  if (!mat) return std::unexpected(mat.error());
  switch (mat->type()) {
    case CV_8UC1:
      return fromMat(*mat, PixelFormat::Gray8);
    case CV_16UC1:
      return fromMat(*mat, PixelFormat::Gray16);
    case CV_8UC3:
    case CV_8UC4: {
      Image image = Image::zeros(std::size_t(mat->cols), std::size_t(mat->rows), PixelFormat::Rgb8);
      const int channels = mat->channels();
      for (int r = 0; r < mat->rows; ++r) {
        const std::uint8_t* s = mat->ptr(r);
        for (int c = 0; c < mat->cols; ++c, s += channels) {
          std::uint8_t* d = image.data.data() + (std::size_t(r) * mat->cols + c) * 3;
          d[0] = s[2];
          d[1] = s[1];
          d[2] = s[0];
        }
      }
      return image;
    }
    default:
      return fail(ErrorCode::Unsupported,
                  what + " has a pixel layout the engine does not use (" +
                      std::to_string(mat->channels()) +
                      " channels); use 8-bit grey, 16-bit grey or 8-bit colour");
  }
}

Status writePng(const fs::path& path, const Image& image) {
  auto bytes = encodePng(image);
  if (!bytes)
    return fail(bytes.error().code,
                "cannot write '" + path.string() + "': " + bytes.error().message);
  return writeBytesAtomic(path, *bytes);
}

Result<Image> readPng(const fs::path& path) { return readFile(path); }

Result<Image> depthToPng16(const Image& depth) {
  if (depth.format != PixelFormat::Depth32F)
    return fail(ErrorCode::InvalidInput,
                "depth must be a Depth32F image, not " + formatName(depth.format));
  if (auto status = checkImage(depth); !status) return std::unexpected(status.error());
  Image out = Image::zeros(depth.width, depth.height, PixelFormat::Gray16);
  const double unitsPerMetre = 1000.0 / kDepthScaleMm;
  for (std::size_t y = 0; y < depth.height; ++y)
    for (std::size_t x = 0; x < depth.width; ++x) {
      const float z = depth.at<float>(x, y);
      if (!std::isfinite(z) || z <= 0) continue;
      const double units = std::round(double(z) * unitsPerMetre);
      if (units > 65535.0) continue;  // beyond kMaxPngDepth: unknown rather than wrong
      out.set<std::uint16_t>(x, y, static_cast<std::uint16_t>(units));
    }
  return out;
}

Result<Image> depthFromPng16(const Image& png16) {
  if (png16.format != PixelFormat::Gray16)
    return fail(ErrorCode::FormatError,
                "a depth PNG must be 16-bit grey (0.1 mm units), not " + formatName(png16.format));
  Image out = Image::zeros(png16.width, png16.height, PixelFormat::Depth32F);
  const double metresPerUnit = kDepthScaleMm / 1000.0;
  for (std::size_t y = 0; y < png16.height; ++y)
    for (std::size_t x = 0; x < png16.width; ++x)
      out.set<float>(x, y, static_cast<float>(png16.at<std::uint16_t>(x, y) * metresPerUnit));
  return out;
}

Status writeDepthPng(const fs::path& path, const Image& depth) {
  auto png = depthToPng16(depth);
  if (!png)
    return fail(png.error().code, "cannot write '" + path.string() + "': " + png.error().message);
  return writePng(path, *png);
}

Result<Image> readDepthPng(const fs::path& path) {
  auto png = readPng(path);
  if (!png) return png;
  auto depth = depthFromPng16(*png);
  if (!depth) return fail(depth.error().code, "'" + path.string() + "': " + depth.error().message);
  return depth;
}

Status writeDepthTiff(const fs::path& path, const Image& depth) {
  if (depth.format != PixelFormat::Depth32F)
    return fail(ErrorCode::InvalidInput, "cannot write '" + path.string() +
                                             "': depth must be a Depth32F image, not " +
                                             formatName(depth.format));
  if (auto status = checkImage(depth); !status) return status;
  auto bytes = encode(depth, ".tiff");
  if (!bytes) return std::unexpected(bytes.error());
  return writeBytesAtomic(path, *bytes);
}

Result<Image> readDepthTiff(const fs::path& path) {
  auto bytes = readBytes(path);
  if (!bytes) return std::unexpected(bytes.error());
  auto mat = decode(*bytes, "'" + path.string() + "'");
  if (!mat) return std::unexpected(mat.error());
  if (mat->type() != CV_32FC1)
    return fail(ErrorCode::FormatError,
                "'" + path.string() + "' is not a single-channel 32-bit float depth image");
  return fromMat(*mat, PixelFormat::Depth32F);
}

}  // namespace pdk::io
