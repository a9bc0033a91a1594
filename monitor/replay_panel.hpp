#pragma once
// The replay panel: open a recording, step through its frames, choose a localization and a
// grasping implementation with their parameters and run them on the frame shown; the results
// go to the twin through signals. Runs on a background thread; the panel waits, the GUI does not.

#include <memory>
#include <optional>

#include <QFutureWatcher>
#include <QWidget>

#include "monitor/replay_session.hpp"

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace pdk::monitor {

class ParamsEditor;

/// Drives a ReplaySession.
class ReplayPanel : public QWidget {
  Q_OBJECT

 public:
  ReplayPanel(std::shared_ptr<ReplaySession> session, QWidget* parent = nullptr);
  ~ReplayPanel() override;

  /// Opens a recording; false (and the reason in the status line) when it cannot.
  bool openRecording(const QString& path);
  /// Shows frame `index` (0-based).
  void showFrame(int index);
  /// Runs the chosen implementations on the frame shown (results arrive in resultReady).
  void runOnFrame();
  /// Chooses implementations and their parameters (keys missing take the defaults).
  void choose(const ServiceChoice& localization, const std::optional<ServiceChoice>& grasping);
  /// Fills the implementation lists from the registry, preselecting the pipeline's choices.
  void setPipelineChoices(const ServiceChoice& localization, const ServiceChoice& grasping);
  bool running() const;
  int currentFrame() const;
  QString statusText() const;
  /// The last result (nullopt before the first run or after a failure).
  const std::optional<ReplayResult>& lastResult() const { return last_; }

 signals:
  void frameShown(std::shared_ptr<const pdk::Frame> frame);
  void resultReady(const pdk::monitor::ReplayResult& result);
  void failed(const QString& message);
  void finishedRun();

 private:
  void fillImplementations();
  void onLocalizationChosen();
  void onGraspingChosen();
  void setStatus(const QString& text, bool error = false);

  std::shared_ptr<ReplaySession> session_;
  QLabel* source_ = nullptr;
  QSpinBox* frame_ = nullptr;
  QPushButton* prev_ = nullptr;
  QPushButton* next_ = nullptr;
  QComboBox* localization_ = nullptr;
  ParamsEditor* localizationParams_ = nullptr;
  QComboBox* grasping_ = nullptr;
  ParamsEditor* graspingParams_ = nullptr;
  QPushButton* run_ = nullptr;
  QLabel* status_ = nullptr;
  QFutureWatcher<Result<ReplayResult>> watcher_;
  std::optional<ReplayResult> last_;
  nlohmann::json pendingLocalization_ = nlohmann::json::object();
  nlohmann::json pendingGrasping_ = nlohmann::json::object();
};

}  // namespace pdk::monitor

Q_DECLARE_METATYPE(pdk::monitor::ReplayResult)
