#pragma once
// The monitor's main window: top bar (cycle state, cycle counter), controls (Start, Pause, Step,
// Stop, Emergency stop, Reset, speed override, Record), the 3D digital twin, the fault banner and
// the panels (statistics, event log, frame image, replay).

#include <filesystem>
#include <functional>
#include <memory>

#include <QMainWindow>

#include "monitor/engine_session.hpp"
#include "monitor/monitor_model.hpp"

class QFrame;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QSlider;
class QTabWidget;
class QHBoxLayout;

namespace pdk::gui {
class SceneView;
class CellScene;
}  // namespace pdk::gui

namespace pdk::monitor {

class DevicePanel;
class EventLogPanel;
class FrameImagePanel;
class ReplayPanel;
class ReplaySession;
class ScriptProcess;
class StatisticsPanel;
class TwinController;

/// The operator's screen.
class MonitorWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MonitorWindow(std::shared_ptr<const plugin::Registry> registry,
                         QWidget* parent = nullptr);
  ~MonitorWindow() override;

  /// Opens an archive and loads its pipeline (the cell appears at once; the engine connects in
  /// the background and the controls unlock when it is ready). An archive with a pipeline script
  /// (pipeline.py) asks the script prompt first: trusted, the script runs in its own process
  /// (`pdk run --trust-script`, output in the Script tab); not trusted, nothing runs.
  Status openArchive(const std::filesystem::path& archive, const SessionOptions& options = {});

  /// Asks whether to run an archive's script: (archive, script text, SHA-256) -> trusted. The
  /// default shows a ScriptTrustDialog; tests answer without a dialog.
  using ScriptPrompt = std::function<bool(const QString&, const QString&, const QString&)>;
  void setScriptPrompt(ScriptPrompt prompt) { scriptPrompt_ = std::move(prompt); }
  /// The lines the running (or last) pipeline script printed.
  const QStringList& scriptOutput() const { return scriptOutput_; }
  ScriptProcess& scriptProcess() { return *script_; }
  /// Cycles a Start runs (0: until the bin is empty).
  void setMaxCycles(int cycles) { maxCycles_ = cycles; }
  /// Folder the Record button writes into (else it asks).
  void setRecordFolder(const std::filesystem::path& dir) { recordFolder_ = dir; }

  EngineSession& session() { return *session_; }
  MonitorModel& model() { return model_; }
  TwinController& twin() { return *twin_; }
  gui::SceneView& view() { return *view_; }
  gui::CellScene& scene() { return *scene_; }
  ReplayPanel& replay() { return *replayPanel_; }
  StatisticsPanel& statistics() { return *statistics_; }
  EventLogPanel& eventLog() { return *log_; }
  FrameImagePanel& frameImage() { return *image_; }
  DevicePanel& devices() { return *devices_; }
  /// The top bar as text: "state | cycle N | picks ..." (for tests and the window title).
  QString topBarText() const;
  /// Shows a panel: "statistics", "log", "image" or "replay".
  void showPanel(const QString& name);

 public slots:
  void start();
  void pause();
  void step();
  void stop();
  void emergencyStop();
  void reset();
  /// Starts or ends recording the live session's frames and events.
  void toggleRecording();

 private:
  void buildUi();
  QWidget* buildTopBar();
  QWidget* buildControls();
  QWidget* buildFaultBanner();
  void updateControls();
  void showFault(const FaultAdvice& advice);
  void onFaultAction(OperatorAction action);
  void message(const QString& text, bool error = false);
  /// openArchive() for an archive that holds a pipeline script.
  Status openScript(const std::filesystem::path& archive, const std::string& script,
                    const std::string& sha256);

  std::shared_ptr<const plugin::Registry> registry_;
  std::unique_ptr<EngineSession> session_;
  MonitorModel model_;
  std::shared_ptr<ReplaySession> replaySession_;
  gui::SceneView* view_ = nullptr;
  std::unique_ptr<gui::CellScene> scene_;
  TwinController* twin_ = nullptr;

  QLabel* state_ = nullptr;
  QLabel* cycle_ = nullptr;
  QLabel* counters_ = nullptr;
  QLabel* recordingLabel_ = nullptr;
  QLabel* message_ = nullptr;
  DevicePanel* devices_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* pause_ = nullptr;
  QPushButton* step_ = nullptr;
  QPushButton* stop_ = nullptr;
  QPushButton* estop_ = nullptr;
  QPushButton* reset_ = nullptr;
  QPushButton* record_ = nullptr;
  QSlider* speed_ = nullptr;
  QLabel* speedLabel_ = nullptr;
  QFrame* faultBanner_ = nullptr;
  QLabel* faultTitle_ = nullptr;
  QLabel* faultDetails_ = nullptr;
  QHBoxLayout* faultActions_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  StatisticsPanel* statistics_ = nullptr;
  EventLogPanel* log_ = nullptr;
  FrameImagePanel* image_ = nullptr;
  ReplayPanel* replayPanel_ = nullptr;
  int maxCycles_ = 0;
  std::filesystem::path recordFolder_;
  ScriptPrompt scriptPrompt_;
  ScriptProcess* script_ = nullptr;
  QPlainTextEdit* scriptLog_ = nullptr;
  QStringList scriptOutput_;
};

}  // namespace pdk::monitor
