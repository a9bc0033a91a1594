// pdk-wizard: builds a picking cell step by step and writes the pipeline archive.
//   pdk-wizard [ARCHIVE] [--screenshot DIR] [--plugin-dir DIR]

#include <cstdio>

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>

#include "app/view/scene_view.hpp"
#include "app/widgets/log_view.hpp"
#include "app/widgets/translations.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/version.hpp"
#include "wizard/wizard_window.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("PickingDK");
  QApplication::setApplicationName("pdk-wizard");
  pdk::gui::installTranslations(app);

  QCommandLineParser parser;
  parser.setApplicationDescription(
      QApplication::translate("main", "Builds a bin-picking cell and writes its pipeline archive."));
  parser.addHelpOption();
  parser.addPositionalArgument("archive", QApplication::translate("main", "Pipeline archive (.pdk) to open."),
                               "[ARCHIVE]");
  QCommandLineOption screenshot("screenshot",
                                QApplication::translate("main", "Write a PNG of every step into DIR and quit."),
                                "DIR");
  QCommandLineOption pluginDir("plugin-dir",
                               QApplication::translate("main", "Load plugins from DIR as well."), "DIR");
  parser.addOption(screenshot);
  parser.addOption(pluginDir);
  parser.process(app);

  pdk::plugin::Registry registry;
  std::vector<pdk::Error> pluginErrors;
  for (const QString& dir : parser.values(pluginDir))
    for (auto& e : registry.loadDirectory(dir.toStdString())) pluginErrors.push_back(e);
  for (const auto& dir : pdk::plugin::Registry::defaultPluginDirs())
    for (auto& e : registry.loadDirectory(dir)) pluginErrors.push_back(e);

  pdk::wizard::WizardWindow window(registry);
  for (const auto& e : pluginErrors)
    window.log()->append(pdk::LogLevel::Warning, QString::fromStdString(e.describe()));
  const bool shots = parser.isSet(screenshot);
  window.setInteractive(!shots);
  window.show();
  const QStringList args = parser.positionalArguments();
  if (!args.isEmpty() && !window.openFile(args.front().toStdString()) && shots) return 2;
  if (shots) {
    const auto files = window.takeScreenshots(parser.value(screenshot).toStdString());
    for (const auto& f : files) std::printf("%s\n", f.c_str());
    return files.size() == static_cast<std::size_t>(window.pageCount()) ? 0 : 1;
  }
  return app.exec();
}
