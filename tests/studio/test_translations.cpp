// The German translation is complete and really used: no unfinished entries in the .ts,
// and the studio's menus come up in German when the language is German.

#include "dv/plugin/pluginmanager.h"
#include "mainwindow/mainwindow.h"

#include <QApplication>
#include <QFile>
#include <QMenuBar>
#include <QTest>
#include <QTranslator>
#include <QXmlStreamReader>

class test_Translations : public QObject
{
    Q_OBJECT

private slots:
    void germanIsComplete();
    void studioComesUpInGerman();
};

void test_Translations::germanIsComplete()
{
    QFile f(QStringLiteral(DV_TS_FILE));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&f);
    int messages = 0;
    QStringList unfinished;
    QString source;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        if (xml.name() == QLatin1String("source")) {
            source = xml.readElementText();
        } else if (xml.name() == QLatin1String("translation")) {
            ++messages;
            const auto type = xml.attributes().value(QLatin1String("type"));
            const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
            if (type == QLatin1String("unfinished") || (text.trimmed().isEmpty() && !source.trimmed().isEmpty()))
                unfinished << source;
        }
    }
    QVERIFY(!xml.hasError());
    QVERIFY2(messages > 100, "the .ts file holds the studio's strings");
    QVERIFY2(unfinished.isEmpty(), qPrintable(QStringLiteral("%1 unfinished German entries, e.g.: %2")
                                                  .arg(unfinished.size())
                                                  .arg(unfinished.mid(0, 5).join(QStringLiteral(" | ")))));
}

void test_Translations::studioComesUpInGerman()
{
    QTranslator translator;
    QVERIFY(translator.load(QStringLiteral("dvstudio_de"), QStringLiteral(DV_BUILD_TRANSLATIONSDIR)));
    QApplication::installTranslator(&translator);
    dv::PluginManager plugins;
    dv::MainWindow w(&plugins);
    QStringList menus;
    for (QAction *a : w.menuBar()->actions())
        menus << a->text();
    QCOMPARE(menus, (QStringList{QStringLiteral("&Datei"), QStringLiteral("&Bearbeiten"), QStringLiteral("&Ansicht"),
                                 QStringLiteral("&Hilfe")}));
    QApplication::removeTranslator(&translator);
}

QTEST_MAIN(test_Translations)
#include "test_translations.moc"
