// The main window as a shell: it shows the editors of the registry, in its order, as modes
// reached with Ctrl+1, Ctrl+2, ...; the File menu carries the editors' own file actions,
// so Ctrl+I (Import) is one action, not two that cancel each other out.

#include "editors/editor.h"
#include "editors/editorregistry.h"
#include "mainwindow/mainwindow.h"
#include "dv/plugin/pluginmanager.h"
#include "uitestsupport.h"

#include <QAction>
#include <QMenuBar>
#include <QTest>

using namespace dv;

class test_MainWindow : public QObject
{
    Q_OBJECT

private slots:
    void editorsComeFromTheRegistryInOrder();
    void ctrlIIsOneActionInTheFileMenu();
};

void test_MainWindow::editorsComeFromTheRegistryInOrder()
{
    PluginManager plugins;
    MainWindow w(&plugins);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCOMPARE(w.editors().size(), editorFactories().size());
    QCOMPARE(w.editors().front()->id(), QStringLiteral("corpus"));
    for (std::size_t k = 0; k < w.editors().size(); ++k) {
        Editor *e = w.editors()[k];
        QCOMPARE(w.editor(e->id()), e);
        QTest::keyClick(&w, Qt::Key(Qt::Key_1 + int(k)), Qt::ControlModifier);
        QCOMPARE(w.currentEditor(), e);
        QVERIFY(e->widget()->isVisible());
    }
}

void test_MainWindow::ctrlIIsOneActionInTheFileMenu()
{
    PluginManager plugins;
    MainWindow w(&plugins);
    const QKeySequence ctrlI(Qt::CTRL | Qt::Key_I);
    QList<QAction *> bound;
    for (QAction *a : w.findChildren<QAction *>()) {
        if (a->shortcuts().contains(ctrlI))
            bound << a;
    }
    QCOMPARE(bound.size(), 1);
    QMenu *file = w.menuBar()->findChild<QMenu *>();
    QVERIFY(file);
    QVERIFY(file->actions().contains(bound.front()));
    // Without a project there is nothing to import into.
    QVERIFY(!bound.front()->isEnabled());
}

QTEST_MAIN(test_MainWindow)
#include "test_mainwindow.moc"
