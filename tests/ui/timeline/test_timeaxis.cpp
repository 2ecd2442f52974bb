// One time axis under every time-aligned view: the labelling timeline, the tracking
// residual plot and a test strip, linked to one TimeAxis, must map each second to the same
// pixel after zooming or scrolling any of them with the mouse; an unlinked view keeps its
// own view. Clicking the residual plot in the Landmarks editor, zoomed in, goes to the
// frame under the mouse. The corpus is the synthetic sample (tracked here with a model
// built from its ground truth).

#include "document/labelsfacet.h"
#include "document/modelsfacet.h"
#include "document/projectdocument.h"
#include "dv/pipeline/aamworkflow.h"
#include "dv/plugin/pluginmanager.h"
#include "dv/store/project.h"
#include "editors/landmarkseditor.h"
#include "mainwindow/mainwindow.h"
#include "media/playback.h"
#include "timeline/timeaxis.h"
#include "timeline/timelinerows.h"
#include "uitestsupport.h"
#include "widgets/residualplot.h"
#include "widgets/timelineview.h"

#include <QApplication>
#include <QPainter>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QVBoxLayout>
#include <QWheelEvent>

using namespace dv;

namespace {

// The "what comes next" of the issue: any view that draws on a TimeAxis with a row.
class TestStrip : public QWidget
{
public:
    explicit TestStrip(TimeAxis *axis)
        : mAxis(axis)
    {
        setFixedHeight(RulerRow::kHeight);
    }
    void paintEvent(QPaintEvent *) override
    {
        QPainter p(this);
        p.fillRect(rect(), Qt::white);
        RulerRow().paint(p, {*mAxis, width(), rect()});
    }
    double toX(double seconds) const { return mAxis->toX(seconds, width()); }

private:
    TimeAxis *mAxis;
};

// A wheel turn of `notches` at `pos`, delivered as the window system delivers it.
void turnWheel(QWidget *w, QPoint pos, int notches, Qt::KeyboardModifiers modifiers)
{
    QWheelEvent e(QPointF(pos), QPointF(w->mapToGlobal(pos)), QPoint(), QPoint(0, 120 * notches), Qt::NoButton,
                  modifiers, Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &e);
}

// The x of the residual plot's current-frame line (its blue, 1.5 px pen), or -1.
int currentFrameLine(const QImage &image)
{
    const int y = image.height() / 2;
    for (int x = TimeAxis::axisLeft(); x < image.width(); ++x) {
        const QColor c = image.pixelColor(x, y);
        if (c.blue() > 150 && c.red() < 110 && c.green() < 140 && std::abs(c.red() - 40) < 40)
            return x;
    }
    return -1;
}

} // namespace

class test_TimeAxis : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void linkedViewsShareOneSecondsToPixelsMapping();
    void anUnlinkedViewKeepsItsOwnView();
    void clickingTheZoomedResidualPlotGoesToTheFrame();

private:
    QTemporaryDir mDir;
    QString mPath;
    struct Views;
};

void test_TimeAxis::initTestCase()
{
    mPath = dvtest::makeSampleProject(mDir, 2);
    auto p = Project::open(mPath.toStdString());
    QCOMPARE(pipeline::annotateFromGroundTruth(*p, 8), 8);
    const pipeline::ProjectModel model = pipeline::buildProjectModel(*p, aam::AamBuildOptions{});
    QVERIFY(pipeline::trackProject(*p, model, {}).frames > 0);
}

// A timeline over a residual plot (and, when linked, a test strip) on the first utterance,
// each on `axis` when given, else on its own.
struct test_TimeAxis::Views
{
    std::unique_ptr<ProjectDocument> doc;
    const Utterance *u = nullptr;
    Playback playback;
    QWidget window;
    TimelineView *timeline = nullptr;
    ResidualPlot *plot = nullptr;
    TestStrip *strip = nullptr;

    Views(const QString &path, TimeAxis *axis)
    {
        QString error;
        doc = ProjectDocument::open(path, &error);
        if (!doc)
            qFatal("%s", qPrintable(error));
        const std::int64_t id = doc->labels().utterances().front().id;
        doc->labels().setCurrentUtterance(id);
        u = doc->labels().utterance(id);
        playback.load(*u);
        window.resize(1000, 520);
        auto *layout = new QVBoxLayout(&window);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->setSpacing(0);
        timeline = new TimelineView(doc.get(), &playback);
        plot = new ResidualPlot;
        layout->addWidget(timeline);
        layout->addWidget(plot);
        if (axis) {
            strip = new TestStrip(axis);
            layout->addWidget(strip);
            timeline->setTimeAxis(axis);
            plot->setTimeAxis(axis);
        }
        timeline->showUtterance(id);
        plot->showFrames(u->fps, u->frameCount);
        plot->setResiduals(std::vector<double>(std::size_t(u->frameCount), 1.0), {}, {}, 0);
        window.show();
    }
};

void test_TimeAxis::linkedViewsShareOneSecondsToPixelsMapping()
{
    TimeAxis axis;
    Views v(mPath, &axis);
    QVERIFY(QTest::qWaitForWindowExposed(&v.window));
    TimelineView *timeline = v.timeline;
    ResidualPlot *plot = v.plot;
    TestStrip *strip = v.strip;
    const Utterance *u = v.u;
    QWidget &window = v.window;
    QCOMPARE(timeline->width(), plot->width());
    const double duration = axis.duration();
    QVERIFY(duration > 1.0);

    auto sameMapping = [&](const char *step) {
        for (double f : {0.0, 0.13, 0.5, 0.77, 1.0}) {
            const double t = axis.viewStart() + f * axis.viewLength();
            const double x = timeline->timeToX(t);
            QVERIFY2(std::abs(strip->toX(t) - x) < 1e-9, step);
            const std::int64_t frame = u->fps.nearestFrame(t);
            QVERIFY2(std::abs(plot->xOf(frame) - timeline->timeToX(u->fps.frameToSeconds(frame))) <= 0.5, step);
            QVERIFY2(std::abs(timeline->xToTime(x) - t) < 1e-9, step);
        }
    };
    sameMapping("at first");

    // Ctrl+wheel on the residual plot zooms everything about the time under the mouse.
    const QPoint at(TimeAxis::axisLeft() + 300, plot->height() / 2);
    const double anchor = timeline->xToTime(at.x());
    turnWheel(plot, at, 3, Qt::ControlModifier);
    QVERIFY(axis.viewLength() < 0.6 * duration);
    QCOMPARE(timeline->viewEnd() - timeline->viewStart(), axis.viewLength());
    QVERIFY(std::abs(timeline->xToTime(at.x()) - anchor) < 1e-9);
    sameMapping("after zooming the plot");

    // The wheel alone on the timeline scrolls them all.
    const double startBefore = axis.viewStart();
    turnWheel(timeline, QPoint(400, timeline->tierRect(0).center().y()), -2, Qt::NoModifier);
    QVERIFY(axis.viewStart() > startBefore);
    sameMapping("after scrolling the timeline");

    // A range dragged on the timeline's ruler, zoomed to: the plot shows the same frames
    // at its edges.
    timeline->zoomToAll();
    const QPoint from(int(timeline->timeToX(0.4)), timeline->rulerRect().center().y());
    const QPoint to(int(timeline->timeToX(0.9)), from.y());
    const double fromTime = timeline->xToTime(from.x());
    const double toTime = timeline->xToTime(to.x());
    QTest::mousePress(timeline, Qt::LeftButton, {}, from);
    QTest::mouseMove(timeline, to);
    QTest::mouseRelease(timeline, Qt::LeftButton, {}, to);
    timeline->zoomToSelection();
    QCOMPARE(axis.viewStart(), fromTime);
    QCOMPARE(axis.viewEnd(), toTime);
    QCOMPARE(plot->frameAt(TimeAxis::axisLeft()), u->fps.nearestFrame(axis.viewStart()));
    QCOMPARE(plot->frameAt(TimeAxis::axisRight(plot->width())), u->fps.nearestFrame(axis.viewEnd()));
    sameMapping("after zooming to a selection");

    // And the pixels agree: the plot's current-frame line is where the timeline puts
    // that frame's time.
    const std::int64_t frame = u->fps.nearestFrame(0.5 * (axis.viewStart() + axis.viewEnd()));
    plot->setCurrentFrame(frame);
    const QImage shot = dvtest::screenshot(&window, QStringLiteral("timeaxis-linked"));
    const QImage plotImage = plot->grab().toImage();
    const int line = currentFrameLine(plotImage);
    QVERIFY2(line >= 0, "no current-frame line in the plot");
    QVERIFY2(std::abs(line - timeline->timeToX(u->fps.frameToSeconds(frame))) <= 1.5,
             qPrintable(QStringLiteral("line at %1, timeline says %2").arg(line).arg(timeline->timeToX(u->fps.frameToSeconds(frame)))));
    QVERIFY(!shot.isNull());
}

void test_TimeAxis::anUnlinkedViewKeepsItsOwnView()
{
    Views v(mPath, nullptr);
    QVERIFY(QTest::qWaitForWindowExposed(&v.window));
    TimelineView *timeline = v.timeline;
    ResidualPlot *plot = v.plot;
    QVERIFY(timeline->timeAxis() != plot->timeAxis());
    const double plotLength = plot->timeAxis()->viewLength();
    turnWheel(timeline, QPoint(500, timeline->tierRect(0).center().y()), 4, Qt::ControlModifier);
    QVERIFY(timeline->viewEnd() - timeline->viewStart() < 0.5 * plotLength);
    QCOMPARE(plot->timeAxis()->viewLength(), plotLength);

    // Linking later adopts the shared view; unlinking goes back to the plot's own.
    plot->setTimeAxis(timeline->timeAxis());
    QCOMPARE(plot->timeAxis()->viewLength(), timeline->viewEnd() - timeline->viewStart());
    plot->setTimeAxis(nullptr);
    QCOMPARE(plot->timeAxis()->viewLength(), plotLength);
}

void test_TimeAxis::clickingTheZoomedResidualPlotGoesToTheFrame()
{
    PluginManager plugins;
    MainWindow window(&plugins);
    window.resize(1280, 860);
    QVERIFY(window.openProject(mPath));
    const std::int64_t id = window.document()->labels().utterances().front().id;
    window.document()->labels().setCurrentUtterance(id);
    window.showEditor(QStringLiteral("landmarks"));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto *editor = qobject_cast<LandmarksEditor *>(window.editor(QStringLiteral("landmarks")));
    QVERIFY(editor);
    ResidualPlot *plot = editor->residualPlot();
    QVERIFY(plot->isVisible());
    QVERIFY(!window.document()->models().track(id).empty());

    // Zoom into the plot's second half, then click a frame there.
    const TimeAxis *axis = plot->timeAxis();
    const int right = TimeAxis::axisRight(plot->width());
    turnWheel(plot, QPoint(right - 40, plot->height() / 2), 4, Qt::ControlModifier);
    QVERIFY(axis->viewLength() < 0.5 * axis->duration());
    const std::int64_t target = plot->frameAt(TimeAxis::axisLeft() + (right - TimeAxis::axisLeft()) * 2 / 3);
    QVERIFY(target > std::int64_t(window.document()->models().track(id).size()) / 2);
    QVERIFY(target != editor->currentFrame());
    const QPoint click(plot->xOf(target), plot->height() / 2);
    QTest::mouseClick(plot, Qt::LeftButton, {}, click);
    QCOMPARE(editor->currentFrame(), target);
    QCOMPARE(qint64(editor->widget()->findChild<QSlider *>()->value()), target);
    const int line = currentFrameLine(plot->grab().toImage());
    QVERIFY2(std::abs(line - click.x()) <= 1, qPrintable(QStringLiteral("line at %1, clicked %2").arg(line).arg(click.x())));
    dvtest::screenshot(&window, QStringLiteral("timeaxis-residual-click"));
}

QTEST_MAIN(test_TimeAxis)
#include "test_timeaxis.moc"
