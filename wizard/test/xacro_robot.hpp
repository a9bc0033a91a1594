#pragma once
// A robot package laid out the way ROS descriptions are, for the import tests: the demo arm as
// NAME/urdf/NAME.urdf with visual and collision meshes of the same file names in different
// folders (package://NAME/meshes/visual/link_1.stl and .../collision/link_1.stl, different
// content), link_6's visual as COLLADA (meshes/visual/link_6.dae, the same triangles as its
// STL, as description packages ship their visuals), and the <gazebo> and <transmission> blocks
// a xacro-generated URDF carries, whose filename attributes are plugins, not meshes.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace pdk::test {

inline std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// The triangles of a binary STL as a COLLADA 1.4 document (Z up, units of the STL).
inline std::string colladaFromBinaryStl(const std::string& stl) {
  std::uint32_t count = 0;
  std::memcpy(&count, stl.data() + 80, 4);
  std::ostringstream positions, indices;
  for (std::uint32_t t = 0; t < count; ++t)
    for (int v = 0; v < 3; ++v) {
      float xyz[3];
      std::memcpy(xyz, stl.data() + 84 + 50 * t + 12 + 12 * v, 12);
      positions << xyz[0] << " " << xyz[1] << " " << xyz[2] << " ";
      indices << 3 * t + static_cast<std::uint32_t>(v) << " ";
    }
  std::ostringstream dae;
  dae << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="mesh" name="mesh"><mesh>
    <source id="mesh-positions"><float_array id="mesh-positions-array" count=")"
      << 9 * count << R"(">)" << positions.str() << R"(</float_array>
      <technique_common><accessor source="#mesh-positions-array" count=")"
      << 3 * count << R"(" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="mesh-vertices"><input semantic="POSITION" source="#mesh-positions"/></vertices>
    <triangles count=")"
      << count << R"("><input semantic="VERTEX" source="#mesh-vertices" offset="0"/><p>)"
      << indices.str() << R"(</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="node">
    <instance_geometry url="#mesh"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  return dae.str();
}

/// Writes the package under `root` and returns the URDF's path.
inline std::filesystem::path writeXacroStyleRobot(const std::filesystem::path& demoRobotDir,
                                                  const std::filesystem::path& root,
                                                  const std::string& name = "kr20_description") {
  namespace fs = std::filesystem;
  const fs::path package = root / name;
  fs::create_directories(package / "urdf");
  fs::create_directories(package / "meshes/visual");
  fs::create_directories(package / "meshes/collision");
  std::string urdf = readFile(demoRobotDir / "kr20_r1810.urdf");
  for (const auto& entry : fs::directory_iterator(demoRobotDir / "meshes")) {
    const std::string file = entry.path().filename().string();
    fs::copy_file(entry.path(), package / "meshes/collision" / file,
                  fs::copy_options::overwrite_existing);
    // The visual copy differs in its 80-byte binary STL header only: same shape, other bytes.
    std::string bytes = readFile(entry.path());
    const std::string header = "visual mesh of " + file;
    bytes.replace(0, header.size(), header);
    std::string visualFile = file;
    if (file == "link_6.stl") {
      visualFile = "link_6.dae";
      std::ofstream(package / "meshes/visual" / visualFile) << colladaFromBinaryStl(bytes);
    } else {
      std::ofstream(package / "meshes/visual" / file, std::ios::binary) << bytes;
    }
    const std::string plain = "filename=\"meshes/" + file + "\"";
    // First occurrence: the <visual>; second: the <collision>.
    const auto visual = urdf.find(plain);
    urdf.replace(visual, plain.size(),
                 "filename=\"package://" + name + "/meshes/visual/" + visualFile + "\"");
    const auto collision = urdf.find(plain);
    urdf.replace(collision, plain.size(),
                 "filename=\"package://" + name + "/meshes/collision/" + file + "\"");
  }
  const std::string extensions = R"(
  <transmission name="trans_1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint_1"><hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface></joint>
    <actuator name="motor_1"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <gazebo reference="link_1"><material>Gazebo/Orange</material></gazebo>
  <gazebo>
    <plugin name="gazebo_ros_control" filename="libgazebo_ros_control.so">
      <robotNamespace>/</robotNamespace>
    </plugin>
  </gazebo>
</robot>)";
  urdf.replace(urdf.rfind("</robot>"), 8, extensions);
  const fs::path file = package / "urdf" / (name + ".urdf");
  std::ofstream(file) << urdf;
  return file;
}

}  // namespace pdk::test
