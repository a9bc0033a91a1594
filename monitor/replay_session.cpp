#include "monitor/replay_session.hpp"

#include <chrono>

#include "engine/io/frame_recorder.hpp"
#include "engine/params/schema.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/services/grasping.hpp"
#include "engine/services/localization.hpp"

namespace pdk::monitor {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ReplaySession::ReplaySession(std::shared_ptr<const plugin::Registry> registry)
    : registry_(std::move(registry)) {}

ReplaySession::~ReplaySession() = default;

void ReplaySession::setCell(const cell::Cell& cell, const std::filesystem::path& dataDir,
                            std::uint64_t seed) {
  cell_ = cell;
  dataDir_ = dataDir;
  seed_ = seed;
  robot_ = nullptr;
  if (!cell.robot.urdf.empty())
    if (auto model = robot::loadRobotModel(cell, dataDir)) robot_ = *model;
}

Status ReplaySession::open(const std::filesystem::path& source) {
  std::filesystem::path folder = source;
  std::optional<archive::LoadedArchive> opened;
  std::error_code ec;
  if (std::filesystem::is_regular_file(source, ec)) {
    auto loaded = archive::openArchive(source);
    if (!loaded) return std::unexpected(loaded.error());
    folder = loaded->dataDir / "frames";
    opened = std::move(*loaded);
  }
  auto frames = io::listFrames(folder);
  if (!frames) return std::unexpected(frames.error());
  if (frames->empty())
    return fail(ErrorCode::NotFound, "'" + source.string() +
                                         "' holds no recorded frame; record a run first (Record in "
                                         "the monitor, or pdk run --record DIR)");
  frames_ = std::move(*frames);
  cachedIndex_.reset();
  cached_.reset();
  if (opened) {
    if (!cell_) setCell(opened->cell, opened->dataDir, opened->pipeline.cycle.seed);
    archive_ = std::move(opened);
  }
  return {};
}

Result<std::shared_ptr<const Frame>> ReplaySession::frame(std::size_t index) {
  if (index >= frames_.size())
    return fail(ErrorCode::InvalidInput, "frame " + std::to_string(index + 1) +
                                             " does not exist; the recording has " +
                                             std::to_string(frames_.size()) + " frames");
  if (cachedIndex_ == index) return cached_;
  auto frame = io::readFrame(frames_[index]);
  if (!frame) return std::unexpected(frame.error());
  cached_ = std::make_shared<const Frame>(std::move(*frame));
  cachedIndex_ = index;
  return cached_;
}

template <class Interface>
Result<std::shared_ptr<Interface>> ReplaySession::make(const ServiceChoice& choice) {
  const auto* impl = registry_->find(Interface::kType, choice.plugin);
  if (!impl)
    return fail(ErrorCode::NotFound, "no " + std::string(toKey(Interface::kType)) +
                                         " implementation named '" + choice.plugin +
                                         "' is loaded; choose one from the list");
  const std::string prefix(toKey(Interface::kType));
  if (auto issues = params::validate(impl->schema, choice.params, prefix); !issues.empty())
    return fail(ErrorCode::InvalidParameter, params::describe(issues));
  auto service = plugin::createAs<Interface>(*registry_, choice.plugin);
  if (!service) return std::unexpected(service.error());
  ServiceContext context;
  context.cell = cell_ ? &*cell_ : nullptr;
  context.dataDir = dataDir_;
  context.robot = robot_;
  context.seed = seed_;
  context.log = [](LogLevel, const std::string&) {};
  if (auto status =
          (*service)->configure(params::withDefaults(impl->schema, choice.params), context);
      !status)
    return std::unexpected(status.error());
  if (auto status = (*service)->connect(std::stop_token{}); !status)
    return std::unexpected(status.error());
  return *service;
}

Result<ReplayResult> ReplaySession::run(std::size_t index, const ServiceChoice& localization,
                                        const std::optional<ServiceChoice>& grasping) {
  if (!cell_)
    return fail(ErrorCode::InvalidInput,
                "replay needs a cell: open the archive the frames were recorded with");
  auto frame = this->frame(index);
  if (!frame) return std::unexpected(frame.error());
  auto localizer = make<Localization>(localization);
  if (!localizer) return std::unexpected(localizer.error());
  ReplayResult result;
  result.frameIndex = index;
  auto start = std::chrono::steady_clock::now();
  auto poses = (*localizer)->localize(**frame, std::stop_token{});
  result.localizeSeconds = secondsSince(start);
  (*localizer)->disconnect();
  if (!poses) return std::unexpected(poses.error());
  result.poses = std::move(*poses);
  if (grasping && !result.poses.empty()) {
    auto grasper = make<Grasping>(*grasping);
    if (!grasper) return std::unexpected(grasper.error());
    GraspRequest request;
    request.frame = frame->get();
    request.objects = result.poses;
    request.robotState.positions = cell_->homeJoints;
    start = std::chrono::steady_clock::now();
    auto grasps = (*grasper)->computeGrasps(request, std::stop_token{});
    result.graspSeconds = secondsSince(start);
    (*grasper)->disconnect();
    if (grasps)
      result.grasps = std::move(*grasps);
    else
      result.graspError = grasps.error();
  }
  return result;
}

}  // namespace pdk::monitor
