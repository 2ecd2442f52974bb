#pragma once
// What both programs do at start-up: identify the application and load the translations
// for the system locale (the program's own and Qt's).

#include <QString>

class QCoreApplication;

namespace dv {

// Sets organisation and application names (for QSettings) and the version.
void setApplicationIdentity(QCoreApplication &app, const QString &applicationName);

// Loads dvstudio_<lang>.qm (from the installed or build-tree translations folder) and
// Qt's own qtbase_<lang>.qm for the system locale, or for DV_LANGUAGE when set (e.g.
// DV_LANGUAGE=de). Returns the language loaded, or empty for English.
QString installTranslators(QCoreApplication &app);

// The translations folder next to the running program: <prefix>/share/dvstudio/translations.
QString translationsDirectory();

} // namespace dv
