#pragma once
// Loading the GUIs' translations (translations/pdk_<lang>.ts compiled to .qm by the build).

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace pdk::gui {

/// Folders searched for pdk_<lang>.qm: $PDK_TRANSLATIONS_DIR, translations/ next to the
/// executable (build tree), then <prefix>/share/pickingdk/translations (installed).
QStringList translationDirs();

/// The language to use: $PDK_LANG, else the QSettings key "language", else the system locale
/// (LANG, LC_ALL, LC_MESSAGES). A two-letter code such as "de", or a locale name.
QString chosenLanguage();

/// Installs the PickingDK translator (and Qt's own, where present) for chosenLanguage() on
/// `app`. Returns the language actually loaded ("de", "es"), or "en" when the UI stays in
/// English (the source language, or no catalogue for the language).
QString installTranslations(QCoreApplication& app);

}  // namespace pdk::gui
