// The Visemes editor on a small discovered project (the synthetic sample corpus, 4
// rendered sentences annotated from its ground truth, tracked, and discovered with a sweep
// of k = 4, 6, ...): choosing k by a click on the knee plot makes a version with that k
// current (and undo gives back the earlier one); a viseme's member plays from its own
// video with its phones; merging, splitting, moving a gesture and renaming change the
// stored model as the user would expect, and undo gives back exactly the earlier model;
// a project without visemes says so and discovers them from its page. Everything is
// checked in the project file and in what the widgets show. Time never passes by itself:
// playback runs on its manual clock.

#include "document/projectdocument.h"
#include "dv/aam/trackstore.h"
#include "dv/media/video.h"
#include "dv/pipeline/aamworkflow.h"
#include "dv/pipeline/discovery.h"
#include "dv/plugin/pluginmanager.h"
#include "dv/store/corpusstore.h"
#include "dv/store/project.h"
#include "dv/visemes/visemestore.h"
#include "editors/visemecharts.h"
#include "editors/visemeseditor.h"
#include "mainwindow/mainwindow.h"
#include "media/playback.h"
#include "uitestsupport.h"
#include "widgets/barchart.h"
#include "widgets/kneeplot.h"
#include "widgets/phonestrip.h"
#include "widgets/videoview.h"
#include "widgets/visemegrid.h"

#include <QAction>
#include <QComboBox>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>
#include <QToolBar>
#include <QUndoGroup>
#include <QUndoStack>

#include <algorithm>
#include <filesystem>

using namespace dv;

class test_VisemesEditor : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void clickingTheKneePlotClustersIntoThatK();
    void aMemberPlaysFromItsOwnVideoWithItsPhones();
    void mergeTwoVisemesAndUndo();
    void splitOneVisemeIntoTwoAndUndo();
    void moveAGestureAndRenameAViseme();
    void theChartsFollowTheModel();
    void aProjectWithoutVisemesOffersTheDiscovery();

public:
    // Not a test: with DV_VISEMES_SCREENSHOT_PROJECT set, the program takes screenshots of
    // the editor on that project for people to look at, and runs no test (see main).
    int screenshotTour();

private:
    void screenshotsOfALargerProject();
    // Opens a fresh copy of `master` in the window, on the Visemes editor.
    void openCopy(const QString &master);
    visemes::VisemeModel storedModel();
    StoredVisemeVersion storedCurrent();
    // Clicks viseme v's cell (with Ctrl: adds it to the selection).
    void clickViseme(int v, Qt::KeyboardModifiers modifiers = {});
    void clickToolButton(QAction *action);
    void undo();
    // The non-empty visemes of the current model, largest first.
    std::vector<int> visemesBySize();

    QTemporaryDir mDir;
    QString mTracked; // tracked, no discovery
    QString mDiscovered; // and discovered
    QString mPath;
    int mCopies = 0;
    std::unique_ptr<PluginManager> mPlugins;
    std::unique_ptr<MainWindow> mWindow;
    VisemesEditor *mEditor = nullptr;
};

void test_VisemesEditor::initTestCase()
{
    // The quick start's steps, small: annotate from the ground truth, build, track; then a
    // copy of that is discovered as `dvtool discover --sweep 4:600:2` would.
    const QString made = dvtest::makeSampleProject(mDir, 4);
    {
        auto p = Project::open(made.toStdString());
        QCOMPARE(pipeline::annotateFromGroundTruth(*p, 12), 12);
        const pipeline::ProjectModel model = pipeline::buildProjectModel(*p, {});
        pipeline::trackProject(*p, model, {});
    }
    mTracked = mDir.filePath(QStringLiteral("tracked.dvproj"));
    mDiscovered = mDir.filePath(QStringLiteral("discovered.dvproj"));
    std::filesystem::copy_file(made.toStdString(), mTracked.toStdString());
    std::filesystem::copy_file(made.toStdString(), mDiscovered.toStdString());
    auto p = Project::open(mDiscovered.toStdString());
    pipeline::DiscoverProjectOptions o;
    o.sweep.first = 4;
    o.sweep.step = 2;
    const auto s = pipeline::discoverProject(*p, o);
    qInfo("%s", s.briefReport().c_str());
    QVERIFY2(s.segment.gestures >= 40, "enough gestures for a sweep and for merging and splitting");
    QVERIFY(VisemeStore(*p).current());
}

void test_VisemesEditor::init()
{
    mPlugins = std::make_unique<PluginManager>();
    mWindow = std::make_unique<MainWindow>(mPlugins.get());
    mWindow->resize(1280, 860);
    mWindow->show();
    QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
    mEditor = mWindow->editor<VisemesEditor>();
    QVERIFY(mEditor);
    mEditor->playback()->setManualClock(true); // time moves only when the test says
}

void test_VisemesEditor::cleanup()
{
    mWindow.reset();
    mPlugins.reset();
}

void test_VisemesEditor::openCopy(const QString &master)
{
    mPath = mDir.filePath(QStringLiteral("copy-%1.dvproj").arg(++mCopies));
    std::filesystem::copy_file(master.toStdString(), mPath.toStdString());
    QVERIFY(mWindow->openProject(mPath));
    mWindow->showEditor(QStringLiteral("visemes"));
    QCOMPARE(mWindow->currentEditor(), mEditor);
}

visemes::VisemeModel test_VisemesEditor::storedModel()
{
    // Read from the file, through a second connection, as another program would.
    auto p = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
    const VisemeStore store(*p);
    return store.load(store.current()->id);
}

StoredVisemeVersion test_VisemesEditor::storedCurrent()
{
    auto p = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
    return *VisemeStore(*p).current();
}

void test_VisemesEditor::clickViseme(int v, Qt::KeyboardModifiers modifiers)
{
    const QRect r = mEditor->grid()->cellRect(v);
    QVERIFY(r.isValid());
    mEditor->gridScroll()->ensureVisible(r.center().x(), r.center().y(), 0, r.height());
    QTest::mouseClick(mEditor->grid(), Qt::LeftButton, modifiers, r.center());
}

void test_VisemesEditor::clickToolButton(QAction *action)
{
    QToolBar *bar = mEditor->toolBars().front();
    QWidget *button = bar->widgetForAction(action);
    QVERIFY(button);
    QVERIFY(button->isEnabled());
    QTest::mouseClick(button, Qt::LeftButton);
}

void test_VisemesEditor::undo()
{
    // A job's progress dialog (shown when a job takes more than 200 ms) took the window's
    // activation; a window manager gives it back when the dialog closes, offscreen we do.
    mWindow->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(mWindow.get()));
    QTest::keySequence(mEditor->grid(), QKeySequence::Undo);
}

std::vector<int> test_VisemesEditor::visemesBySize()
{
    const visemes::VisemeModel m = storedModel();
    std::vector<int> v;
    for (int i = 0; i < m.visemeCount(); ++i)
        if (!m.viseme(i).members.empty())
            v.push_back(i);
    std::stable_sort(v.begin(), v.end(),
                     [&](int a, int b) { return m.viseme(a).members.size() > m.viseme(b).members.size(); });
    return v;
}

void test_VisemesEditor::clickingTheKneePlotClustersIntoThatK()
{
    openCopy(mDiscovered);
    QCOMPARE(mEditor->pages()->currentIndex(), 1);
    const StoredVisemeVersion before = storedCurrent();
    KneePlot *plot = mEditor->kneePlot();
    QVERIFY(plot->points().size() >= 3);
    QCOMPARE(plot->chosenK(), before.visemes);
    QCOMPARE(plot->knee(), before.visemes); // discovery clusters at the knee
    dvtest::screenshot(mWindow.get(), QStringLiteral("visemes-editor"));

    // A k of the sweep other than the current one.
    int k = 0;
    for (const KneePlot::Point &pt : plot->points())
        if (pt.k != before.visemes && (k == 0 || std::abs(pt.k - 8) < std::abs(k - 8)))
            k = pt.k;
    QTest::mouseClick(plot, Qt::LeftButton, {}, plot->pointOf(k));
    // The job has run (runJob waits for it); the new version is current, with that k.
    const StoredVisemeVersion after = storedCurrent();
    QVERIFY(after.id != before.id);
    QCOMPARE(after.visemes, k);
    QCOMPARE(after.gestureRun, before.gestureRun);
    QCOMPARE(storedModel().visemeCount(), k);
    QCOMPARE(plot->chosenK(), k);
    QCOMPARE(int(mEditor->grid()->cells().size()), storedModel().nonEmptyVisemeCount());

    // Undo gives the earlier version back as the current one; redo the new one.
    undo();
    QCOMPARE(storedCurrent().id, before.id);
    QCOMPARE(plot->chosenK(), before.visemes);
    mWindow->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(mWindow.get()));
    QTest::keySequence(mEditor->grid(), QKeySequence::Redo);
    QCOMPARE(storedCurrent().id, after.id);
}

void test_VisemesEditor::aMemberPlaysFromItsOwnVideoWithItsPhones()
{
    openCopy(mDiscovered);
    const visemes::VisemeModel m = storedModel();
    const int v = visemesBySize().front();
    clickViseme(v);
    QCOMPARE(mEditor->shownViseme(), v);
    QTableWidget *table = mEditor->members();
    QCOMPARE(table->rowCount(), int(m.viseme(v).members.size()));
    dvtest::screenshot(mWindow.get(), QStringLiteral("visemes-members"));

    // The second member (the first is shown already when the viseme opens).
    const int row = 1;
    const QRect cell = table->visualItemRect(table->item(row, 0));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(table->currentRow(), row);
    const visemes::GestureInfo &g = m.gesture(std::size_t(m.viseme(v).members[std::size_t(row)]));
    QCOMPARE(table->item(row, 0)->text(), QString::fromStdString(g.utterance));

    QTest::mouseClick(mEditor->playButton(), Qt::LeftButton);
    QVERIFY(mEditor->playback()->isPlaying());
    // The video shows the member's first frame, of its own utterance's video.
    QCOMPARE(mEditor->video()->frameIndex(), qint64(g.firstFrame));
    std::string video;
    {
        auto p = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
        for (const UtteranceSummary &u : CorpusStore(*p).utterances())
            if (u.name == g.utterance)
                video = u.videoPath;
    }
    QVERIFY(!video.empty());
    const Image truth = VideoReader(video).frame(g.firstFrame);
    const QImage shown = mEditor->video()->image().convertToFormat(QImage::Format_RGB888);
    QCOMPARE(shown.size(), QSize(truth.width, truth.height));
    QVERIFY(shown == QImage(truth.pixels.data(), truth.width, truth.height, truth.width * 3, QImage::Format_RGB888));
    // Its phones are the ones shown as the gesture's.
    QStringList phones;
    for (const std::string &p : g.phones)
        phones << QString::fromStdString(p);
    QCOMPARE(mEditor->phoneStrip()->gesturePhones(), phones);

    // It plays to its last frame and stops there.
    mEditor->playback()->advance(double(g.endFrame - g.firstFrame) * mEditor->playback()->fps().frameDuration() + 0.1);
    QVERIFY(!mEditor->playback()->isPlaying());
    QCOMPARE(mEditor->video()->frameIndex(), qint64(g.endFrame - 1));
}

void test_VisemesEditor::mergeTwoVisemesAndUndo()
{
    openCopy(mDiscovered);
    const visemes::VisemeModel before = storedModel();
    const std::vector<int> bySize = visemesBySize();
    // The two smallest, the second clicked being the lower index: the lower survives.
    int a = bySize[bySize.size() - 1], b = bySize[bySize.size() - 2];
    if (a < b)
        std::swap(a, b);
    const std::size_t na = before.viseme(a).members.size(), nb = before.viseme(b).members.size();
    const int cells = int(mEditor->grid()->cells().size());
    QVERIFY(!mEditor->mergeAction()->isEnabled());
    clickViseme(a);
    clickViseme(b, Qt::ControlModifier);
    QCOMPARE(mEditor->grid()->selection(), (QList<int>{a, b}));
    clickToolButton(mEditor->mergeAction());

    const visemes::VisemeModel merged = storedModel();
    QCOMPARE(merged.visemeCount(), before.visemeCount());
    QCOMPARE(merged.viseme(b).members.size(), na + nb);
    QCOMPARE(merged.viseme(a).members.size(), std::size_t(0));
    QCOMPARE(merged.nonEmptyVisemeCount(), before.nonEmptyVisemeCount() - 1);
    for (int v = 0; v < before.visemeCount(); ++v)
        if (v != a && v != b)
            QCOMPARE(merged.viseme(v).members, before.viseme(v).members);
    // The browser follows: one cell fewer, the survivor's count under it, and its members.
    QCOMPARE(int(mEditor->grid()->cells().size()), cells - 1);
    QVERIFY(!mEditor->grid()->cellRect(a).isValid());
    for (const VisemeGrid::Cell &c : mEditor->grid()->cells())
        if (c.viseme == b)
            QVERIFY2(c.caption.startsWith(QStringLiteral("%1 gesture").arg(na + nb)), qPrintable(c.caption));
    QCOMPARE(mEditor->shownViseme(), b);
    QCOMPARE(mEditor->members()->rowCount(), int(na + nb));
    dvtest::screenshot(mWindow.get(), QStringLiteral("visemes-merged"));

    undo();
    const visemes::VisemeModel restored = storedModel();
    QCOMPARE(restored.viseme(a).members.size(), na);
    QCOMPARE(restored.viseme(b).members.size(), nb);
    QVERIFY(restored.serialise() == before.serialise()); // exactly the earlier model
    QCOMPARE(int(mEditor->grid()->cells().size()), cells);
    QVERIFY(mEditor->grid()->cellRect(a).isValid());
}

void test_VisemesEditor::splitOneVisemeIntoTwoAndUndo()
{
    openCopy(mDiscovered);
    const visemes::VisemeModel before = storedModel();
    const int v = visemesBySize().front();
    const std::vector<std::int32_t> original = before.viseme(v).members;
    QVERIFY(original.size() >= 2);
    clickViseme(v);
    clickToolButton(mEditor->splitAction());

    const visemes::VisemeModel split = storedModel();
    QCOMPARE(split.visemeCount(), before.visemeCount() + 1);
    const int added = before.visemeCount();
    const auto &one = split.viseme(v).members, &two = split.viseme(added).members;
    QVERIFY(!one.empty());
    QVERIFY(!two.empty());
    // The two parts partition the original members.
    std::vector<std::int32_t> both = one;
    both.insert(both.end(), two.begin(), two.end());
    std::sort(both.begin(), both.end());
    QCOMPARE(both, original);
    QCOMPARE(one.size() + two.size(), original.size());
    // The old median stays with the part that keeps the number.
    QCOMPARE(split.labels()[std::size_t(before.viseme(v).medoid)], v);
    QVERIFY(mEditor->grid()->cellRect(added).isValid());
    QCOMPARE(mEditor->grid()->selection(), (QList<int>{added, v}));
    dvtest::screenshot(mWindow.get(), QStringLiteral("visemes-split"));

    undo();
    QVERIFY(storedModel().serialise() == before.serialise());
    QVERIFY(!mEditor->grid()->cellRect(added).isValid());
}

void test_VisemesEditor::moveAGestureAndRenameAViseme()
{
    openCopy(mDiscovered);
    const visemes::VisemeModel before = storedModel();
    const std::vector<int> bySize = visemesBySize();
    const int from = bySize[0], to = bySize[1];
    clickViseme(from);
    QTableWidget *table = mEditor->members();
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, table->visualItemRect(table->item(0, 0)).center());
    const std::int32_t g = before.viseme(from).members[0];
    QComboBox *target = mEditor->moveTarget();
    const int index = target->findData(to);
    QVERIFY(index >= 0);
    target->setFocus();
    // Home, then Down to the target: the combo box moves with the keys as a person would.
    QTest::keyClick(target, Qt::Key_Home);
    for (int i = 0; i < index; ++i)
        QTest::keyClick(target, Qt::Key_Down);
    QCOMPARE(target->currentData().toInt(), to);
    QTest::mouseClick(mEditor->moveButton(), Qt::LeftButton);
    visemes::VisemeModel moved = storedModel();
    QCOMPARE(moved.labels()[std::size_t(g)], to);
    QCOMPARE(moved.viseme(from).members.size(), before.viseme(from).members.size() - 1);
    QCOMPARE(moved.viseme(to).members.size(), before.viseme(to).members.size() + 1);
    QCOMPARE(mEditor->members()->rowCount(), int(before.viseme(from).members.size()) - 1);

    // Name the viseme: type it and press Enter.
    QLineEdit *name = mEditor->nameEdit();
    name->selectAll();
    QTest::keyClicks(name, QStringLiteral("open jaw"));
    QTest::keyClick(name, Qt::Key_Return);
    QCOMPARE(storedModel().name(from), std::string("open jaw"));
    QVERIFY(mEditor->visemeTitle(from).contains(QStringLiteral("open jaw")));
    bool titled = false;
    for (const VisemeGrid::Cell &c : mEditor->grid()->cells())
        titled |= c.viseme == from && c.title.contains(QStringLiteral("open jaw"));
    QVERIFY(titled);

    undo();
    QCOMPARE(storedModel().name(from), std::string());
    undo();
    QVERIFY(storedModel().serialise() == before.serialise());
}

void test_VisemesEditor::theChartsFollowTheModel()
{
    openCopy(mDiscovered);
    const visemes::VisemeModel m = storedModel();
    const int v = visemesBySize().front();
    clickViseme(v);
    VisemeCharts *charts = mEditor->charts();
    // The phone strings of the shown viseme, most frequent first.
    mEditor->tabs()->setCurrentIndex(1);
    const auto &bars = charts->phoneStringChart()->bars();
    QCOMPARE(int(bars.size()), int(std::min<std::size_t>(30, m.viseme(v).phoneStrings.size())));
    QCOMPARE(bars.front().value, double(m.viseme(v).phoneStrings.front().count));
    dvtest::screenshot(mWindow.get(), QStringLiteral("visemes-phone-strings"));

    // Figure 6 for a phone of the model: one bar per non-empty viseme; their sum is the
    // number of gestures spanning the phone.
    mEditor->tabs()->setCurrentIndex(2);
    QComboBox *phone = charts->spreadPhone();
    const std::string p = m.phones().front() == "sil" && m.phones().size() > 1 ? m.phones()[1] : m.phones().front();
    phone->setCurrentIndex(phone->findText(QString::fromStdString(p)));
    std::int64_t spanning = 0;
    for (std::size_t i = 0; i < m.gestureCount(); ++i) {
        const auto &ph = m.gesture(i).phones;
        spanning += std::find(ph.begin(), ph.end(), p) != ph.end() ? 1 : 0;
    }
    double sum = 0;
    for (const BarChart::Bar &b : charts->spreadChart()->bars())
        sum += b.value;
    QCOMPARE(sum, double(spanning));
    QCOMPARE(int(charts->spreadChart()->bars().size()), m.nonEmptyVisemeCount());
    dvtest::screenshot(mWindow.get(), QStringLiteral("visemes-spread"));
    // Clicking a bar shows that viseme.
    const int bar = int(charts->spreadVisemes().size()) - 1;
    QTest::mouseClick(charts->spreadChart(), Qt::LeftButton, {},
                      charts->spreadChart()->barRect(bar).center().toPoint() - QPoint(0, 1));
    QCOMPARE(mEditor->shownViseme(), charts->spreadVisemes().back());

    // Figure 7: the shares of gestures by the phones they span add up to 100%.
    mEditor->tabs()->setCurrentIndex(3);
    double shares = 0;
    for (const BarChart::Bar &b : charts->phonesPerGestureChart()->bars())
        shares += b.value;
    QVERIFY(std::abs(shares - 100.0) < 1e-6);
    dvtest::screenshot(mWindow.get(), QStringLiteral("visemes-phones-per-gesture"));
}

void test_VisemesEditor::aProjectWithoutVisemesOffersTheDiscovery()
{
    // Opened after a project with visemes, nothing of those is left in the views.
    openCopy(mDiscovered);
    QVERIFY(!mEditor->grid()->cells().empty());
    openCopy(mTracked);
    QCOMPARE(mEditor->pages()->currentIndex(), 0);
    QVERIFY(mEditor->grid()->cells().empty());
    QVERIFY(mEditor->charts()->spreadChart()->bars().empty());
    QCOMPARE(mEditor->members()->rowCount(), 0);
    QVERIFY2(mEditor->emptyPageText().contains(QStringLiteral("no dynamic visemes yet")),
             qPrintable(mEditor->emptyPageText()));
    QVERIFY(mEditor->emptyPageText().contains(QStringLiteral("dvtool discover")));
    dvtest::screenshot(mWindow.get(), QStringLiteral("visemes-empty"));
    // A small sweep for a small corpus: typed into the boxes.
    for (const auto &[box, value] : {std::pair{mEditor->sweepFirst(), 4}, std::pair{mEditor->sweepStep(), 4}}) {
        box->setFocus();
        box->selectAll();
        QTest::keyClicks(box, QString::number(value));
        QTest::keyClick(box, Qt::Key_Tab);
        QCOMPARE(box->value(), value);
    }
    QTest::mouseClick(mEditor->discoverButton(), Qt::LeftButton);
    QCOMPARE(mEditor->pages()->currentIndex(), 1);
    const StoredVisemeVersion v = storedCurrent();
    QVERIFY(v.visemes >= 4);
    QCOMPARE(mEditor->kneePlot()->knee(), v.visemes);
    QCOMPARE(mEditor->kneePlot()->points().front().k, 4);
    // The discovery is an undoable step: undo leaves no model current again.
    QCOMPARE(mWindow->document()->undoStack()->undoText(), QStringLiteral("Discover Visemes"));
    undo();
    QCOMPARE(mEditor->pages()->currentIndex(), 0);
    QVERIFY(mEditor->emptyPageText().contains(QStringLiteral("No viseme model version is current")));
}

// Screenshots of the editor on a bigger project than the tests build, for people to look
// at: DV_VISEMES_SCREENSHOT_PROJECT names a discovered project (a copy: opening it
// upgrades its format), DV_SCREENSHOT_DIR where the PNGs go.
int test_VisemesEditor::screenshotTour()
{
    init();
    screenshotsOfALargerProject();
    const bool failed = QTest::currentTestFailed();
    cleanup();
    return failed ? 1 : 0;
}

void test_VisemesEditor::screenshotsOfALargerProject()
{
    const QString path = qEnvironmentVariable("DV_VISEMES_SCREENSHOT_PROJECT");
    QVERIFY(mWindow->openProject(path));
    mWindow->showEditor(QStringLiteral("visemes"));
    mEditor->grid()->setTick(1);
    dvtest::screenshot(mWindow.get(), QStringLiteral("larger-browser"));
    const std::vector<VisemeGrid::Cell> &cells = mEditor->grid()->cells();
    QVERIFY(cells.size() > 4);
    clickViseme(cells[3].viseme);
    QTableWidget *table = mEditor->members();
    if (table->rowCount() > 1)
        QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, table->visualItemRect(table->item(1, 0)).center());
    dvtest::screenshot(mWindow.get(), QStringLiteral("larger-members"));
    for (int tab = 1; tab < 4; ++tab) {
        mEditor->tabs()->setCurrentIndex(tab);
        dvtest::screenshot(mWindow.get(), QStringLiteral("larger-tab-%1").arg(tab));
    }
    clickViseme(cells[5].viseme, Qt::ControlModifier);
    dvtest::screenshot(mEditor->widget(), QStringLiteral("larger-two-selected"));
}

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    test_VisemesEditor test;
    if (!qEnvironmentVariableIsEmpty("DV_VISEMES_SCREENSHOT_PROJECT"))
        return test.screenshotTour();
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}
#include "test_visemeseditor.moc"
