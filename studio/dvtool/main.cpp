// dvtool: DV Studio's command line. The commands live in cmd_*.cpp; this is just start-up.

#include "appsupport.h"
#include "cli.h"

#include <QGuiApplication>

int main(int argc, char *argv[])
{
    // A GUI application on the offscreen platform: dvtool never opens a window, but the
    // plots it writes (cluster --sweep --png) need fonts, which only a QGuiApplication has.
    // Offscreen works with no display at all.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    dv::setApplicationIdentity(app, QStringLiteral("dvtool"));
    dv::installTranslators(app);
    dvtool::Cli cli;
    dvtool::registerProjectCommands(cli);
    dvtool::registerLabelCommands(cli);
    dvtool::registerSampleCommands(cli);
    dvtool::registerAamCommands(cli);
    dvtool::registerDiscoverCommands(cli);
    return cli.run(QCoreApplication::arguments());
}
