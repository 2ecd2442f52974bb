// The corpus editor: the table shows what the project holds, and opening a row switches
// to the labelling editor on that utterance.

#include "document/labelsfacet.h"
#include "document/projectdocument.h"
#include "dv/plugin/pluginmanager.h"
#include "dv/store/corpusstore.h"
#include "dv/store/project.h"
#include "editors/corpuseditor.h"
#include "editors/labellingeditor.h"
#include "mainwindow/mainwindow.h"
#include "models/utterancetablemodel.h"
#include "uitestsupport.h"

#include <QTableView>
#include <QTest>

using namespace dv;

class test_CorpusEditor : public QObject
{
    Q_OBJECT

private slots:
    void tableShowsTheCorpus();
    void doubleClickOpensTheLabellingEditor();
    void aProjectThatFailsToOpenIsLeftUntouched();
};

void test_CorpusEditor::tableShowsTheCorpus()
{
    QTemporaryDir dir;
    const QString path = dvtest::makeGridProject(dir);
    PluginManager plugins;
    MainWindow w(&plugins);
    QVERIFY(w.openProject(path));
    QTableView *table = w.editor<CorpusEditor>()->table();
    QAbstractItemModel *model = table->model();
    QCOMPARE(model->rowCount(), 2);
    QStringList names;
    for (int r = 0; r < 2; ++r)
        names << model->index(r, UtteranceTableModel::Name).data().toString();
    names.sort();
    QCOMPARE(names, (QStringList{QStringLiteral("bbaf2n"), QStringLiteral("swwp2s")}));
    for (int r = 0; r < 2; ++r) {
        QCOMPARE(model->index(r, UtteranceTableModel::Frames).data().toString(), QStringLiteral("75"));
        QCOMPARE(model->index(r, UtteranceTableModel::FrameRate).data().toString(), QStringLiteral("25 fps"));
        const bool labelled = model->index(r, UtteranceTableModel::Name).data().toString() == QStringLiteral("swwp2s");
        QCOMPARE(model->index(r, UtteranceTableModel::Phones).data().toInt(), labelled ? 16 : 0);
        QCOMPARE(model->index(r, UtteranceTableModel::Status).data().toString(),
                 labelled ? QStringLiteral("labelled") : QStringLiteral("no labels"));
    }
}

void test_CorpusEditor::doubleClickOpensTheLabellingEditor()
{
    QTemporaryDir dir;
    const QString path = dvtest::makeGridProject(dir);
    PluginManager plugins;
    MainWindow w(&plugins);
    w.resize(1000, 700);
    QVERIFY(w.openProject(path));
    w.showEditor(QStringLiteral("corpus"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTableView *table = w.editor<CorpusEditor>()->table();
    int row = -1;
    for (int r = 0; r < table->model()->rowCount(); ++r) {
        if (table->model()->index(r, 0).data().toString() == QStringLiteral("swwp2s"))
            row = r;
    }
    QVERIFY(row >= 0);
    const QRect cell = table->visualRect(table->model()->index(row, 0));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(w.currentEditor(), static_cast<Editor *>(w.editor<LabellingEditor>()));
    QCOMPARE(w.document()->labels().currentUtterance(), *dv::CorpusStore(w.document()->project()).findUtterance("swwp2s"));
}

void test_CorpusEditor::aProjectThatFailsToOpenIsLeftUntouched()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("broken.dvproj"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("not a project");
    f.close();
    PluginManager plugins;
    MainWindow w(&plugins);
    QVERIFY(!w.openProject(path));
    QVERIFY(!w.document());
    QFile g(path);
    QVERIFY(g.open(QIODevice::ReadOnly));
    QCOMPARE(g.readAll(), QByteArray("not a project"));
}

QTEST_MAIN(test_CorpusEditor)
#include "test_corpuseditor.moc"
