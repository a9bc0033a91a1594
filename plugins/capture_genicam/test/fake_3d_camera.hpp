#pragma once
// The fake camera as a 3D camera: its own GenICam description with the two 3D pixel formats
// added to PixelFormat and the Scan3d features as constants (selector-dependent scale and
// offset, millimetres, focal length and principal point, invalid-data flag off). The fake
// device keeps its registers, so every feature it had still works; it streams a 3D format's
// payload size but fills only Mono8 with a pattern, so a 3D frame's raw values are arbitrary.

#include <arv.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "plugins/capture_genicam/test/fake_camera.hpp"

namespace pdk::capture_genicam::test {

/// What the description below declares.
struct Fake3dFeatures {
  static constexpr double focalLength = 800, principalU = 159.5, principalV = 119.5;
  static constexpr double scaleC = 0.25, offsetC = 600;  // mm per raw value, mm
  static constexpr double offsetA = -40, offsetB = 25;   // mm, scale 1
};

/// `xml` (the fake camera's own description) with the 3D pixel formats and Scan3d features.
inline std::string with3dFeatures(std::string xml) {
  const std::string pixelValue = "<pValue>PixelFormatRegister</pValue>";
  const auto at = xml.find(pixelValue);
  if (at == std::string::npos) return {};
  xml.insert(at, R"(<EnumEntry Name="Coord3D_C16" NameSpace="Standard"><Value>17825976</Value></EnumEntry>
		<EnumEntry Name="Coord3D_ABC32f" NameSpace="Standard"><Value>39846080</Value></EnumEntry>
		)");
  const auto end = xml.rfind("</RegisterDescription>");
  if (end == std::string::npos) return {};
  xml.insert(end, R"(
	<Enumeration Name="Scan3dCoordinateSelector" NameSpace="Standard">
		<EnumEntry Name="CoordinateA"><Value>0</Value></EnumEntry>
		<EnumEntry Name="CoordinateB"><Value>1</Value></EnumEntry>
		<EnumEntry Name="CoordinateC"><Value>2</Value></EnumEntry>
		<pValue>Scan3dCoordinateSelectorValue</pValue>
	</Enumeration>
	<Integer Name="Scan3dCoordinateSelectorValue"><Value>2</Value></Integer>
	<SwissKnife Name="Scan3dCoordinateScale" NameSpace="Standard">
		<pVariable Name="SEL">Scan3dCoordinateSelectorValue</pVariable>
		<Formula>(SEL=2)?0.25:1</Formula>
	</SwissKnife>
	<SwissKnife Name="Scan3dCoordinateOffset" NameSpace="Standard">
		<pVariable Name="SEL">Scan3dCoordinateSelectorValue</pVariable>
		<Formula>(SEL=2)?600:((SEL=0)?-40:25)</Formula>
	</SwissKnife>
	<Enumeration Name="Scan3dDistanceUnit" NameSpace="Standard">
		<EnumEntry Name="Millimeter"><Value>0</Value></EnumEntry>
		<Value>0</Value>
	</Enumeration>
	<Float Name="Scan3dFocalLength" NameSpace="Standard"><Value>800</Value></Float>
	<Float Name="Scan3dPrincipalPointU" NameSpace="Standard"><Value>159.5</Value></Float>
	<Float Name="Scan3dPrincipalPointV" NameSpace="Standard"><Value>119.5</Value></Float>
	<Integer Name="Scan3dInvalidDataFlagValue"><Value>0</Value></Integer>
	<Boolean Name="Scan3dInvalidDataFlag" NameSpace="Standard">
		<pValue>Scan3dInvalidDataFlagValue</pValue>
		<OnValue>1</OnValue>
		<OffValue>0</OffValue>
	</Boolean>
	<Float Name="Scan3dInvalidDataValue" NameSpace="Standard"><Value>0</Value></Float>
)");
  return xml;
}

/// Restarts `fake` as a 3D camera: reads its own description from the running camera, writes
/// the 3D one to a temporary file and starts it with that. False (and a test failure) when any
/// step fails.
inline bool startAs3dCamera(FakeCamera& fake) {
  if (!fake.start()) return false;
  GError* error = nullptr;
  ArvCamera* camera = arv_camera_new(FakeCamera::address(), &error);
  if (!camera) {
    ADD_FAILURE() << "cannot open the fake camera: " << (error ? error->message : "");
    g_clear_error(&error);
    return false;
  }
  size_t size = 0;
  const char* xml = arv_device_get_genicam_xml(arv_camera_get_device(camera), &size);
  const std::string description = with3dFeatures(xml ? std::string(xml, size) : std::string());
  g_object_unref(camera);
  if (description.empty()) {
    ADD_FAILURE() << "the fake camera's GenICam description has no PixelFormatRegister";
    return false;
  }
  const auto file = std::filesystem::temp_directory_path() /
                    ("pdk-fake-3d-camera-" + std::to_string(::getpid()) + ".xml");
  std::ofstream(file) << description;
  const bool started = fake.start(0, file.string());
  std::filesystem::remove(file);  // read once at start
  return started;
}

}  // namespace pdk::capture_genicam::test
