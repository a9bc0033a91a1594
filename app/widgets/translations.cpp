#include "app/widgets/translations.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace pdk::gui {

QStringList translationDirs() {
  QStringList dirs;
  const QString fromEnv = qEnvironmentVariable("PDK_TRANSLATIONS_DIR");
  if (!fromEnv.isEmpty()) dirs << fromEnv;
  const QString exeDir = QCoreApplication::applicationDirPath();
  dirs << exeDir + "/translations" << exeDir + "/../share/pickingdk/translations";
  return dirs;
}

QString chosenLanguage() {
  const QString fromEnv = qEnvironmentVariable("PDK_LANG");
  if (!fromEnv.isEmpty()) return fromEnv;
  const QString fromSettings = QSettings().value("language").toString();
  if (!fromSettings.isEmpty()) return fromSettings;
  return QLocale::system().name();
}

QString installTranslations(QCoreApplication& app) {
  const QLocale locale(chosenLanguage());
  if (locale.language() == QLocale::English || locale.language() == QLocale::C) return "en";
  auto* pdk = new QTranslator(&app);
  bool loaded = false;
  for (const QString& dir : translationDirs()) {
    if (pdk->load(locale, "pdk", "_", QDir::cleanPath(dir), ".qm")) {
      loaded = true;
      break;
    }
  }
  if (!loaded) {
    delete pdk;
    return "en";
  }
  app.installTranslator(pdk);
  // Qt's own strings (standard buttons of message boxes and file dialogs), when installed.
  auto* qt = new QTranslator(&app);
  if (qt->load(locale, "qtbase", "_", QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    app.installTranslator(qt);
  else
    delete qt;
  QLocale::setDefault(locale);
  return QLocale::languageToCode(locale.language());
}

}  // namespace pdk::gui
