#include "wizard/document.hpp"

#include <numbers>
#include <set>

#include <QUndoCommand>

#include "engine/archive/archive.hpp"
#include "engine/archive/requirements.hpp"
#include "engine/cell/cell_json.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "wizard/model_import.hpp"

namespace pdk::wizard {
namespace fs = std::filesystem;
namespace {

nlohmann::json stateJson(const DocumentState& s) {
  return {{"cell", cell::toJson(s.cell)}, {"pipeline", pipeline::toJson(s.pipeline)}};
}

/// One undo step: the state before and after an edit.
class SnapshotCommand : public QUndoCommand {
 public:
  SnapshotCommand(Document* doc, DocumentState before, DocumentState after, const QString& text,
                  int mergeKey)
      : QUndoCommand(text),
        doc_(doc),
        before_(std::move(before)),
        after_(std::move(after)),
        mergeKey_(mergeKey) {}

  void undo() override { doc_->restore(before_); }
  void redo() override { doc_->restore(after_); }
  int id() const override { return mergeKey_; }
  bool mergeWith(const QUndoCommand* other) override {
    if (other->id() != mergeKey_) return false;
    after_ = static_cast<const SnapshotCommand*>(other)->after_;
    return true;
  }

 private:
  Document* doc_;
  DocumentState before_, after_;
  int mergeKey_;
};

}  // namespace

Document::Document(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, &Document::titleChanged);
  reset();
}

Document::~Document() {
  // The undo stack reports a clean change while it is destroyed; nobody must hear it then.
  disconnect(&undo_, nullptr, nullptr, nullptr);
}

void Document::newStagingDir() {
  staging_ = std::make_unique<QTemporaryDir>(QDir::tempPath() + "/pdk-wizard-XXXXXX");
}

void Document::reset() {
  newStagingDir();
  state_ = {};
  state_.cell.name = "new cell";
  // A cell.json needs a camera with valid intrinsics: start from a common 3D sensor above the
  // bin, which the camera step then adjusts.
  auto& camera = state_.cell.camera;
  camera.intrinsics = {1280, 1024, 2200, 2200, 639.5, 511.5};
  camera.worldFromCamera = poseFromXyzRpy({1.0, 0.0, 1.75}, {std::numbers::pi, 0.0, 0.0});
  state_.cell.bin.pose.translation() = Eigen::Vector3d(1.0, 0.0, 0.4);
  state_.pipeline.name = "new pipeline";
  state_.pipeline.steps = pipeline::standardSteps();
  // As good as the demo: capture ahead during the drop, and a bin shake when nothing can be
  // picked (the steps page turns it off for a cell without a vibrator).
  state_.pipeline.cycle.captureAhead = true;
  state_.pipeline.agitation = pipeline::BinAgitation{};
  state_.pipeline.unrecognised.action = pipeline::UnrecognisedAction::Shake;
  filePath_.clear();
  undo_.clear();
  urdfRobot_.reset();
  robot_.reset();
  robotKey_.clear();
  tcpKey_.clear();
  emit changed();
  emit titleChanged();
}

Status Document::open(const fs::path& archive) {
  auto next = std::make_unique<QTemporaryDir>(QDir::tempPath() + "/pdk-wizard-XXXXXX");
  if (!next->isValid())
    return fail(ErrorCode::InvalidInput, "cannot create a temporary folder to open the archive");
  auto loaded = archive::openArchive(archive, fs::path(next->path().toStdString()) / "data");
  if (!loaded) return std::unexpected(loaded.error());
  staging_ = std::move(next);
  state_ = {loaded->cell, loaded->pipeline};
  filePath_ = archive;
  undo_.clear();
  urdfRobot_.reset();
  robot_.reset();
  robotKey_.clear();
  tcpKey_.clear();
  emit changed();
  emit titleChanged();
  return {};
}

fs::path Document::dataDir() const {
  const fs::path root = staging_->path().toStdString();
  // An opened archive is unpacked into data/ (openArchive wants a new folder).
  return fs::is_directory(root / "data") ? root / "data" : root;
}

bool Document::hasFile(const std::string& archivePath) const {
  return !archivePath.empty() && fs::is_regular_file(dataDir() / archivePath);
}

Status Document::save(const fs::path& file, const plugin::Registry* registry) {
  archive::ArchiveContents contents;
  contents.creator = "PickingDK wizard";
  contents.cell = state_.cell;
  contents.pipeline = state_.pipeline;
  auto required = archive::requiredPlugins(state_.pipeline, registry);
  if (!required) return std::unexpected(required.error());
  contents.requiredPlugins = *required;

  const fs::path data = dataDir();
  std::set<std::string> files;
  for (const auto& f : cell::referencedFiles(state_.cell)) {
    if (!hasFile(f))
      return fail(ErrorCode::NotFound,
                  "the model file " + f + " is missing from the document; load it again");
    files.insert(f);
  }
  if (!state_.cell.robot.urdf.empty())
    for (const auto& f : urdfMeshFiles(data, state_.cell.robot.urdf)) files.insert(f);
  // Recorded frames of an opened archive stay in it.
  if (fs::is_directory(data / "frames"))
    for (const auto& entry : fs::recursive_directory_iterator(data / "frames"))
      if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), data).generic_string());
  for (const auto& f : files) contents.files[f] = data / f;

  std::error_code ec;
  if (!file.parent_path().empty() && !fs::is_directory(file.parent_path(), ec))
    return fail(ErrorCode::NotFound,
                "the folder " + file.parent_path().string() + " does not exist; choose another");
  if (auto written = archive::writeArchive(file, contents); !written) return written;
  filePath_ = file;
  undo_.setClean();
  emit titleChanged();
  return {};
}

void Document::edit(const QString& text, const std::function<void(DocumentState&)>& change,
                    int mergeKey) {
  DocumentState after = state_;
  change(after);
  if (stateJson(after) == stateJson(state_)) return;
  undo_.push(new SnapshotCommand(this, state_, std::move(after), text, mergeKey));
}

void Document::restore(const DocumentState& state) {
  state_ = state;
  emit changed();
}

Result<std::string> Document::importModel(const fs::path& source, const std::string& folder) {
  std::string ext = source.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".urdf" || ext == ".xml") return importUrdfFile(source, dataDir(), folder);
  return importMeshFile(source, dataDir(), folder);
}

void Document::rebuildRobot() const {
  const auto& c = state_.cell;
  const std::string key = cell::toJson(c)["robot"].dump();
  if (key != robotKey_) {
    robotKey_ = key;
    tcpKey_.clear();
    urdfRobot_.reset();
    robot_.reset();
    robotError_.clear();
    if (c.robot.urdf.empty()) return;
    ++robotLoads_;
    auto model = robot::loadRobotModel(c, dataDir());
    if (!model) {
      robotError_ = QString::fromStdString(model.error().message);
      return;
    }
    urdfRobot_ = *model;
  }
  const std::string tcp = cell::toJson(c)["tool"]["tcp"].dump();
  if (!urdfRobot_ || tcp == tcpKey_) return;
  tcpKey_ = tcp;
  robot_ = urdfRobot_->withTool(c.tool.flangeFromTcp);
}

std::shared_ptr<const robot::RobotModel> Document::robotModel() const {
  rebuildRobot();
  return robot_;
}

}  // namespace pdk::wizard
