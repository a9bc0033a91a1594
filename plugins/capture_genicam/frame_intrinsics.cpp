#include "plugins/capture_genicam/frame_intrinsics.hpp"

namespace pdk::capture_genicam {

namespace {

std::string size(std::size_t width, std::size_t height) {
  return std::to_string(width) + " x " + std::to_string(height);
}

}  // namespace

Result<CameraIntrinsics> chooseIntrinsics(IntrinsicsSource source,
                                          const std::optional<CameraIntrinsics>& device,
                                          const std::optional<CameraIntrinsics>& cell,
                                          std::size_t width, std::size_t height,
                                          const std::string& label) {
  if (source != IntrinsicsSource::Cell && device && device->isValid()) return *device;
  if (source == IntrinsicsSource::Device)
    return fail(ErrorCode::InvalidInput,
                label + " reports no intrinsics (Scan3dFocalLength, Scan3dPrincipalPointU/V); "
                        "set intrinsics to cell and give them in the cell's camera");
  if (!cell || !cell->isValid())
    return fail(ErrorCode::InvalidInput,
                label + " reports no intrinsics (Scan3dFocalLength, Scan3dPrincipalPointU/V) and "
                        "the cell's camera has none; calibrate the camera and enter fx, fy, cx, "
                        "cy for its " + size(width, height) + " images in the cell");
  if (cell->width != width || cell->height != height)
    return fail(ErrorCode::InvalidInput,
                label + " sends " + size(width, height) + " images but the cell's camera "
                        "intrinsics are for " + size(cell->width, cell->height) +
                        "; set the camera's width and height to match, or enter the "
                        "intrinsics of this image size in the cell");
  return *cell;
}

}  // namespace pdk::capture_genicam
