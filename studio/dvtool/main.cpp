// dvtool: DV Studio's command line. The commands live in cmd_*.cpp; this is just start-up.

#include "appsupport.h"
#include "cli.h"

#include <QCoreApplication>

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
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
