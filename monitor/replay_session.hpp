#pragma once
// ReplaySession: offline replay of recorded frames (a `pdk run --record` folder, a FrameRecorder
// folder, or an archive with frames/). Steps through the frames and runs any localization and
// grasping implementation of the registry on one of them, without a robot, so plugins and
// parameters can be switched and re-run on the same frame.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/archive/archive.hpp"
#include "engine/cell/cell.hpp"
#include "engine/core/frame.hpp"
#include "engine/core/grasp.hpp"
#include "engine/core/object_pose.hpp"
#include "engine/plugin/registry.hpp"

namespace pdk::robot {
class RobotModel;
}

namespace pdk::monitor {

/// An implementation and its parameters (validated against its schema before use).
struct ServiceChoice {
  std::string plugin;
  nlohmann::json params = nlohmann::json::object();
};

/// What one replay run found on a frame.
struct ReplayResult {
  std::size_t frameIndex = 0;
  std::vector<ObjectPose> poses;
  std::vector<Grasp> grasps;
  std::optional<Error> graspError;  ///< grasping failed; the poses still count
  double localizeSeconds = 0;       ///< wall clock
  double graspSeconds = 0;
};

/// Frames of a recording plus the cell they were taken in.
class ReplaySession {
 public:
  explicit ReplaySession(std::shared_ptr<const plugin::Registry> registry);
  ~ReplaySession();

  /// The cell the services are configured with (from the live archive); `seed` as the run's.
  void setCell(const cell::Cell& cell, const std::filesystem::path& dataDir, std::uint64_t seed);
  /// Opens a recording folder, or an archive whose frames/ hold one (its cell is then used unless
  /// setCell was called). NotFound when there is no frame.
  Status open(const std::filesystem::path& folderOrArchive);

  std::size_t frameCount() const { return frames_.size(); }
  const std::filesystem::path& framePath(std::size_t index) const { return frames_.at(index); }
  /// Reads frame `index` (the last one read is kept).
  Result<std::shared_ptr<const Frame>> frame(std::size_t index);
  /// Runs localization (and grasping when given) on frame `index`.
  Result<ReplayResult> run(std::size_t index, const ServiceChoice& localization,
                           const std::optional<ServiceChoice>& grasping);
  bool hasCell() const { return cell_.has_value(); }
  const std::optional<cell::Cell>& cell() const { return cell_; }
  const std::filesystem::path& dataDir() const { return dataDir_; }
  std::shared_ptr<const plugin::Registry> registry() const { return registry_; }

 private:
  template <class Interface>
  Result<std::shared_ptr<Interface>> make(const ServiceChoice& choice);

  std::shared_ptr<const plugin::Registry> registry_;
  std::optional<cell::Cell> cell_;
  std::filesystem::path dataDir_;
  std::uint64_t seed_ = 1;
  std::shared_ptr<const robot::RobotModel> robot_;
  std::optional<archive::LoadedArchive> archive_;  ///< keeps an opened archive's folder alive
  std::vector<std::filesystem::path> frames_;
  std::optional<std::size_t> cachedIndex_;
  std::shared_ptr<const Frame> cached_;
};

}  // namespace pdk::monitor
