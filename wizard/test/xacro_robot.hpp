#pragma once
// A robot package laid out the way ROS descriptions are, for the import tests: the demo arm as
// NAME/urdf/NAME.urdf with visual and collision meshes of the same file names in different
// folders (package://NAME/meshes/visual/link_1.stl and .../collision/link_1.stl, different
// content), and the <gazebo> and <transmission> blocks a xacro-generated URDF carries, whose
// filename attributes are plugins, not meshes.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace pdk::test {

inline std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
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
    std::ofstream(package / "meshes/visual" / file, std::ios::binary) << bytes;
    const std::string plain = "filename=\"meshes/" + file + "\"";
    // First occurrence: the <visual>; second: the <collision>.
    const auto visual = urdf.find(plain);
    urdf.replace(visual, plain.size(),
                 "filename=\"package://" + name + "/meshes/visual/" + file + "\"");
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
