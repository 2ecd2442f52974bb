// The tracked lips over the video in the labelling editor, as `dvstudio --play PROJECT`
// shows them (MainWindow::playFirstUtterance, which main() calls for --play): while the
// first utterance plays, the overlay's colour lies on the stored track's landmarks of the
// frame shown, and nowhere else; an utterance without a track shows the video alone; and
// an utterance tracked in the landmarks editor shows its track on returning to the
// labelling editor. Checked in the grabbed pixels, against the track in the project file.

#include "document/labelsfacet.h"
#include "document/projectdocument.h"
#include "dv/aam/trackstore.h"
#include "dv/pipeline/aamworkflow.h"
#include "dv/plugin/pluginmanager.h"
#include "dv/store/corpusstore.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"
#include "editors/labellingeditor.h"
#include "editors/landmarkseditor.h"
#include "mainwindow/mainwindow.h"
#include "media/playback.h"
#include "uitestsupport.h"
#include "widgets/landmarkview.h"
#include "widgets/timelineview.h"
#include "widgets/videoview.h"

#include <QComboBox>
#include <QTest>
#include <QToolBar>

using namespace dv;

namespace {

// The overlay of an unflagged track is drawn in (90, 255, 120); antialiased over the skin
// and lips of the synthetic mouth it stays far greener than anything in the video.
bool isOverlayGreen(QRgb c)
{
    return qGreen(c) > 170 && qGreen(c) - qRed(c) > 70 && qGreen(c) - qBlue(c) > 40;
}

struct OverlayCheck
{
    int pointsCovered = 0; // landmarks with overlay colour within 2 px
    int green = 0; // overlay-coloured pixels in the picture
    int greenAway = 0; // of those, more than 6 px outside the track's bounding box
};

// Looks for the overlay in `grab` (the video view's pixels) at the track's landmarks.
OverlayCheck checkOverlay(const QImage &grab, const QRect &imageRect, QSize frameSize, const Shape2d &track)
{
    OverlayCheck r;
    const double sx = double(imageRect.width()) / frameSize.width(),
                 sy = double(imageRect.height()) / frameSize.height();
    QRectF box;
    for (const Point2d &p : track) {
        const QPointF w(imageRect.left() + p.x * sx, imageRect.top() + p.y * sy);
        box = box.isNull() ? QRectF(w, QSizeF(0.01, 0.01)) : box.united(QRectF(w, QSizeF(0.01, 0.01)));
        bool found = false;
        for (int dy = -2; dy <= 2 && !found; ++dy)
            for (int dx = -2; dx <= 2 && !found; ++dx)
                found = isOverlayGreen(grab.pixel(int(w.x()) + dx, int(w.y()) + dy));
        r.pointsCovered += found;
    }
    box.adjust(-6, -6, 6, 6);
    for (int y = imageRect.top(); y < imageRect.bottom(); ++y)
        for (int x = imageRect.left(); x < imageRect.right(); ++x)
            if (isOverlayGreen(grab.pixel(x, y))) {
                ++r.green;
                r.greenAway += !box.contains(x, y);
            }
    return r;
}

int greenPixels(const QImage &image)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            n += isOverlayGreen(image.pixel(x, y));
    return n;
}

} // namespace

class test_TrackedOverlay : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void playDrawsTheTrackedLipsOverTheVideo();
    void anUntrackedUtteranceShowsTheVideoAlone();
    void trackingInTheLandmarksEditorShowsInTheLabellingEditor();

private:
    std::vector<StoredTrackFrame> storedTrack(std::int64_t utterance);
    // Advances the (manual) play clock to the middle of `frame`.
    void playTo(std::int64_t frame);

    QTemporaryDir mDir;
    QString mMaster;
    QString mPath;
    int mCopies = 0;
    std::int64_t mTracked = 0; // the first utterance, tracked
    std::int64_t mUntracked = 0; // the second, not
    std::unique_ptr<PluginManager> mPlugins;
    std::unique_ptr<MainWindow> mWindow;
    Playback *mPlayback = nullptr;
};

void test_TrackedOverlay::initTestCase()
{
    // The quick start's steps, small: annotate from the ground truth, build, track (here
    // only the first of two utterances).
    mMaster = dvtest::makeSampleProject(mDir, 2);
    auto p = Project::open(mMaster.toStdString());
    QCOMPARE(pipeline::annotateFromGroundTruth(*p, 10), 10);
    const pipeline::ProjectModel model = pipeline::buildProjectModel(*p, {});
    const auto utterances = CorpusStore(*p).utterances();
    mTracked = utterances[0].id;
    mUntracked = utterances[1].id;
    pipeline::trackProject(*p, model, {mTracked});
    QCOMPARE(std::int64_t(TrackStore(*p).track(mTracked, model.id).size()), utterances[0].frameCount);
    QVERIFY(TrackStore(*p).track(mUntracked, model.id).empty());
}

void test_TrackedOverlay::init()
{
    mPath = mDir.filePath(QStringLiteral("copy-%1.dvproj").arg(++mCopies));
    std::filesystem::copy_file(mMaster.toStdString(), mPath.toStdString());
    mPlugins = std::make_unique<PluginManager>();
    mWindow = std::make_unique<MainWindow>(mPlugins.get());
    mWindow->resize(1280, 860);
    mWindow->show();
    QVERIFY(QTest::qWaitForWindowExposed(mWindow.get()));
    mPlayback = mWindow->editor<LabellingEditor>()->playback();
    mPlayback->setManualClock(true); // time moves only when the test says
    QVERIFY(mWindow->openProject(mPath));
}

void test_TrackedOverlay::cleanup()
{
    mWindow.reset();
    mPlugins.reset();
}

std::vector<StoredTrackFrame> test_TrackedOverlay::storedTrack(std::int64_t utterance)
{
    auto reader = Project::open(mPath.toStdString(), OpenMode::ReadOnly);
    const auto model = ModelStore(*reader).newestModel("aam");
    return model ? TrackStore(*reader).track(utterance, model->id) : std::vector<StoredTrackFrame>{};
}

void test_TrackedOverlay::playTo(std::int64_t frame)
{
    const double target = mPlayback->fps().frameToSeconds(frame) + 0.5 / mPlayback->fps().fps();
    mPlayback->advance(target - mPlayback->position());
}

void test_TrackedOverlay::playDrawsTheTrackedLipsOverTheVideo()
{
    mWindow->playFirstUtterance();
    QCOMPARE(mWindow->currentEditor(), static_cast<Editor *>(mWindow->editor<LabellingEditor>()));
    QCOMPARE(mWindow->document()->labels().currentUtterance(), mTracked);
    QVERIFY(mPlayback->isPlaying());
    VideoView *video = mWindow->editor<LabellingEditor>()->videoView();
    const auto track = storedTrack(mTracked);
    QVERIFY(!track.empty());

    // Two unflagged frames a second apart, where the mouth has moved.
    std::vector<std::int64_t> frames;
    for (std::int64_t f = 15; f < std::int64_t(track.size()) && frames.size() < 2; ++f)
        if (!track[std::size_t(f)].flagged && (frames.empty() || f >= frames.back() + 30))
            frames.push_back(f);
    QCOMPARE(frames.size(), std::size_t(2));
    for (std::int64_t f : frames) {
        playTo(f);
        QVERIFY(mPlayback->isPlaying());
        QCOMPARE(video->frameIndex(), f);
        const QImage grab = dvtest::screenshot(video, QStringLiteral("play-tracked-frame-%1").arg(f));
        QVERIFY(greenPixels(video->image()) == 0); // the video itself has no such colour
        const OverlayCheck c
            = checkOverlay(grab, video->imageRect(), video->image().size(), track[std::size_t(f)].points);
        qInfo("frame %lld: %d of 34 landmarks under the overlay, %d overlay pixels, %d away from the mouth",
              qlonglong(f), c.pointsCovered, c.green, c.greenAway);
        QVERIFY2(c.pointsCovered >= 32, qPrintable(QString::number(c.pointsCovered)));
        QVERIFY2(c.green > 300, qPrintable(QString::number(c.green)));
        QCOMPARE(c.greenAway, 0);
    }
    // The overlay of the first frame checked is not where the second frame's lips are: it
    // follows the track, frame by frame.
    const Shape2d &a = track[std::size_t(frames[0])].points, &b = track[std::size_t(frames[1])].points;
    double moved = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        moved = std::max(moved, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
    QVERIFY2(moved > 3, qPrintable(QString::number(moved)));
    dvtest::screenshot(mWindow.get(), QStringLiteral("play-tracked"));
}

void test_TrackedOverlay::anUntrackedUtteranceShowsTheVideoAlone()
{
    mWindow->playFirstUtterance();
    mPlayback->pause();
    // Choose the second utterance in the editor's utterance box, with the keyboard.
    auto *box = mWindow->findChild<QToolBar *>(QStringLiteral("labellingToolBar"))->findChild<QComboBox *>();
    QVERIFY(box);
    box->setFocus();
    QTest::keyClick(box, Qt::Key_Down);
    QCOMPARE(mWindow->document()->labels().currentUtterance(), mUntracked);
    VideoView *video = mWindow->editor<LabellingEditor>()->videoView();
    mWindow->editor<LabellingEditor>()->timeline()->setFocus();
    QTest::keyClick(mWindow->editor<LabellingEditor>()->timeline(), Qt::Key_Space); // play
    QVERIFY(mPlayback->isPlaying());
    playTo(40);
    QCOMPARE(video->frameIndex(), 40);
    const QImage grab = dvtest::screenshot(video, QStringLiteral("play-untracked"));
    int colours = 0;
    QSet<QRgb> seen;
    for (int y = video->imageRect().top(); y < video->imageRect().bottom(); y += 5)
        for (int x = video->imageRect().left(); x < video->imageRect().right(); x += 5)
            seen.insert(grab.pixel(x, y));
    colours = int(seen.size());
    QVERIFY2(colours > 100, "the frame is drawn");
    QCOMPARE(greenPixels(grab), 0);
}

void test_TrackedOverlay::trackingInTheLandmarksEditorShowsInTheLabellingEditor()
{
    // The second utterance in the labelling editor, at a frame: no overlay yet.
    mWindow->document()->labels().setCurrentUtterance(mUntracked);
    mWindow->showEditor(QStringLiteral("labelling"));
    VideoView *video = mWindow->editor<LabellingEditor>()->videoView();
    QCOMPARE(greenPixels(video->grab().toImage()), 0);

    // Track it in the landmarks editor (Ctrl+T) and come back.
    mWindow->showEditor(QStringLiteral("landmarks"));
    LandmarkView *view = mWindow->editor<LandmarksEditor>()->view();
    view->setFocus();
    QTest::keyClick(view, Qt::Key_T, Qt::ControlModifier);
    const auto track = storedTrack(mUntracked);
    QVERIFY(!track.empty());
    mWindow->showEditor(QStringLiteral("labelling"));
    const std::int64_t f = video->frameIndex();
    QVERIFY(f >= 0);
    const QImage grab = dvtest::screenshot(video, QStringLiteral("tracked-in-landmarks-editor"));
    QVERIFY2(!track[std::size_t(f)].flagged, "the frame shown is flagged, drawn in another colour");
    const OverlayCheck c = checkOverlay(grab, video->imageRect(), video->image().size(), track[std::size_t(f)].points);
    QVERIFY2(
        c.pointsCovered >= 32,
        qPrintable(QStringLiteral("%1 of 34 landmarks of frame %2 under the overlay").arg(c.pointsCovered).arg(f)));
    QCOMPARE(c.greenAway, 0);
}

QTEST_MAIN(test_TrackedOverlay)
#include "test_trackedoverlay.moc"
