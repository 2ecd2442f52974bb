#include "appsupport.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace dv {

void setApplicationIdentity(QCoreApplication &app, const QString &applicationName)
{
    app.setOrganizationName(QStringLiteral("DVStudio"));
    app.setOrganizationDomain(QStringLiteral("dvstudio.invalid"));
    app.setApplicationName(applicationName);
    app.setApplicationVersion(QStringLiteral(DV_VERSION));
}

QString translationsDirectory()
{
    const QDir bin(QCoreApplication::applicationDirPath());
    return QDir::cleanPath(bin.absoluteFilePath(QStringLiteral("../") + QStringLiteral(DV_INSTALL_TRANSLATIONSDIR)));
}

QString installTranslators(QCoreApplication &app)
{
    const QString forced = qEnvironmentVariable("DV_LANGUAGE");
    const QLocale locale = forced.isEmpty() ? QLocale::system() : QLocale(forced);
    if (!forced.isEmpty())
        QLocale::setDefault(locale);
    auto *own = new QTranslator(&app);
    QString loaded;
    if (own->load(locale, QStringLiteral("dvstudio"), QStringLiteral("_"), translationsDirectory())) {
        app.installTranslator(own);
        loaded = locale.name();
    } else {
        delete own;
    }
    auto *qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        app.installTranslator(qt);
    else
        delete qt;
    return loaded;
}

} // namespace dv
