#pragma once
// Which pinhole intrinsics a GenICam frame carries: the device's Scan3d features or the cell's
// camera, as the `intrinsics` parameter says, and always of the image's own size.

#include <cstddef>
#include <optional>
#include <string>

#include "engine/core/camera.hpp"
#include "engine/core/error.hpp"
#include "plugins/capture_genicam/genicam_settings.hpp"

namespace pdk::capture_genicam {

/// The intrinsics for a width x height image from `device` (Scan3dFocalLength and
/// Scan3dPrincipalPoint, if the camera has them) or `cell` (the cell's camera, if valid).
/// InvalidInput naming the camera (`label`) and what to do when the chosen source has none or
/// they are for another image size.
Result<CameraIntrinsics> chooseIntrinsics(IntrinsicsSource source,
                                          const std::optional<CameraIntrinsics>& device,
                                          const std::optional<CameraIntrinsics>& cell,
                                          std::size_t width, std::size_t height,
                                          const std::string& label);

}  // namespace pdk::capture_genicam
