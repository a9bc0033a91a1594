#pragma once
// The wizard's document: the cell and the pipeline being edited, the model files that go into
// the archive, undo/redo, the file it was opened from. No widgets: pages edit it through
// edit(), so it is testable on its own.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <QObject>
#include <QString>
#include <QTemporaryDir>
#include <QUndoStack>

#include "engine/cell/cell.hpp"
#include "engine/core/error.hpp"
#include "engine/pipeline/pipeline_spec.hpp"

namespace pdk::plugin {
class Registry;
}
namespace pdk::robot {
class RobotModel;
}

namespace pdk::wizard {

/// The cell and the pipeline together: what one undo step restores.
struct DocumentState {
  cell::Cell cell;
  pipeline::PipelineSpec pipeline;
};

/// An archive being written: cell, pipeline and the model files in a staging folder laid out
/// like the archive (models/...), so the 3D view, the robot model and validation read them by
/// the same relative paths the archive will use.
class Document : public QObject {
  Q_OBJECT

 public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  /// An empty cell with the standard action steps.
  void reset();
  /// Opens an existing archive for editing (validated and unpacked into the staging folder).
  /// On error the document is unchanged.
  Status open(const std::filesystem::path& archive);
  /// Writes the archive atomically with every referenced model file; an existing file is only
  /// replaced by a complete, verified archive. On error the document keeps its state and stays
  /// modified, nothing is lost.
  Status save(const std::filesystem::path& archive, const plugin::Registry* registry);

  const cell::Cell& cell() const { return state_.cell; }
  const pipeline::PipelineSpec& pipeline() const { return state_.pipeline; }
  const DocumentState& state() const { return state_; }

  /// Changes the document through `change` as one undoable step named `text`. Consecutive
  /// edits with the same non-negative `mergeKey` merge into one step (typing, dragging).
  void edit(const QString& text, const std::function<void(DocumentState&)>& change,
            int mergeKey = -1);
  /// Sets the state without an undo step (used by undo/redo).
  void restore(const DocumentState& state);

  /// Copies a model file from disk into the staging folder under `folder` (e.g.
  /// "models/part") and returns its archive path. A URDF brings the mesh files it names by
  /// relative path or package:// along, keeping their layout.
  Result<std::string> importModel(const std::filesystem::path& source, const std::string& folder);
  /// The staging folder: cell paths are relative to it.
  std::filesystem::path dataDir() const;
  /// True when the archive path exists in the staging folder.
  bool hasFile(const std::string& archivePath) const;

  /// The robot model of the current cell (null when there is no robot or it does not load; the
  /// error is in robotError()). Rebuilt when the robot or tool changes.
  std::shared_ptr<const robot::RobotModel> robotModel() const;
  QString robotError() const { return robotError_; }
  /// How often the URDF was read (for the tests: edits that do not touch the robot read none).
  int robotLoads() const { return robotLoads_; }

  QUndoStack* undoStack() { return &undo_; }
  /// True when there are changes since the last open or save.
  bool isModified() const { return !undo_.isClean(); }
  /// The archive the document was opened from or last saved to (empty for a new document).
  const std::filesystem::path& filePath() const { return filePath_; }

 signals:
  /// The cell or pipeline changed (edit, undo, redo, open, reset).
  void changed();
  /// The file path or the modified flag changed.
  void titleChanged();

 private:
  void newStagingDir();
  void rebuildRobot() const;

  DocumentState state_;
  QUndoStack undo_;
  std::unique_ptr<QTemporaryDir> staging_;
  std::filesystem::path filePath_;
  /// The robot as its URDF gives it, reloaded only when cell.robot changes; robot_ is it with
  /// the tool's TCP, which changes cheaply (typing in the TCP fields reloads nothing).
  mutable std::shared_ptr<const robot::RobotModel> urdfRobot_;
  mutable std::shared_ptr<const robot::RobotModel> robot_;
  mutable std::string robotKey_;
  mutable std::string tcpKey_;
  mutable int robotLoads_ = 0;
  mutable QString robotError_;
};

}  // namespace pdk::wizard
