#include "labellingeditor.h"

#include "document/gesturesfacet.h"
#include "document/labelsfacet.h"
#include "document/landmarksfacet.h"
#include "document/modelsfacet.h"
#include "document/projectdocument.h"
#include "dv/aam/landmarkscheme.h"
#include "dv/plugin/labelio.h"
#include "dv/plugin/qtconvert.h"
#include "media/playback.h"
#include "widgets/timelineview.h"
#include "widgets/videoview.h"

#include <QAction>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QSplitter>
#include <QToolBar>

namespace dv {

LabellingEditor::LabellingEditor(const LabelIO *labelIO, QObject *parent)
    : Editor(parent)
    , mLabelIO(labelIO)
    , mPlayback(new Playback(this))
    , mSplitter(new QSplitter(Qt::Vertical))
    , mToolBar(new QToolBar(tr("Labelling")))
    , mUtteranceBox(new QComboBox)
{
    mToolBar->setObjectName(QStringLiteral("labellingToolBar"));
    mUtteranceBox->setMinimumContentsLength(18);
    mUtteranceBox->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    mUtteranceBox->setToolTip(tr("The utterance being labelled"));
    mToolBar->addWidget(mUtteranceBox);
    connect(mUtteranceBox, &QComboBox::activated, this, [this](int index) {
        if (mDocument)
            mDocument->labels().setCurrentUtterance(mUtteranceBox->itemData(index).toLongLong());
    });
    mToolBar->addSeparator();

    auto add = [this](const QString &icon, const QString &text, const QKeySequence &key, auto slot) {
        QAction *a = mToolBar->addAction(QIcon::fromTheme(icon), text);
        if (!key.isEmpty()) {
            a->setShortcut(key);
            a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
            a->setToolTip(QStringLiteral("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText)));
        }
        connect(a, &QAction::triggered, this, slot);
        // The shortcuts work wherever the focus is inside the editor.
        mSplitter->addAction(a);
        mDocumentActions << a;
        return a;
    };
    add(QStringLiteral("media-skip-backward"), tr("Previous Frame"), QKeySequence(Qt::Key_Comma),
        [this] { stepFrames(-1); });
    mPlay = add(QStringLiteral("media-playback-start"), tr("Play / Pause"), QKeySequence(Qt::Key_Space),
                [this] { togglePlay(); });
    add(QStringLiteral("media-skip-forward"), tr("Next Frame"), QKeySequence(Qt::Key_Period),
        [this] { stepFrames(1); });
    add(QStringLiteral("media-playlist-repeat"), tr("Play Selection"), QKeySequence(), [this] {
        mTimeline->playSelection();
    })->setToolTip(tr("Play the selection (Tab)"));
    mToolBar->addSeparator();
    add(QStringLiteral("zoom-in"), tr("Zoom In"), QKeySequence(QKeySequence::ZoomIn), [this] { mTimeline->zoomIn(); });
    add(QStringLiteral("zoom-out"), tr("Zoom Out"), QKeySequence(QKeySequence::ZoomOut),
        [this] { mTimeline->zoomOut(); });
    add(QStringLiteral("zoom-fit-best"), tr("Show All"), QKeySequence(Qt::CTRL | Qt::Key_0),
        [this] { mTimeline->zoomToAll(); });
    add(QStringLiteral("zoom-select"), tr("Zoom to Selection"), QKeySequence(Qt::CTRL | Qt::Key_E),
        [this] { mTimeline->zoomToSelection(); });
    mToolBar->addSeparator();
    mSnap = mToolBar->addAction(QIcon::fromTheme(QStringLiteral("snap-orthogonal")), tr("Snap to Frames"));
    mSnap->setCheckable(true);
    mSnap->setToolTip(tr("Put new and moved boundaries on video frame starts"));
    mSnap->setChecked(QSettings().value(QStringLiteral("labelling/snapToFrames"), true).toBool());
    connect(mSnap, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue(QStringLiteral("labelling/snapToFrames"), on);
        if (mTimeline)
            mTimeline->setSnapToFrames(on);
    });
    mDocumentActions << mSnap;
    mGestures = mToolBar->addAction(QIcon::fromTheme(QStringLiteral("view-list-details")), tr("Show Gestures"));
    mGestures->setCheckable(true);
    mGestures->setChecked(QSettings().value(QStringLiteral("labelling/showGestures"), true).toBool());
    connect(mGestures, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue(QStringLiteral("labelling/showGestures"), on);
        if (mTimeline)
            mTimeline->setShowGestures(on);
    });
    mToolBar->addSeparator();
    add(QStringLiteral("document-export"), tr("Export Labels..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E),
        [this] { exportLabels(); });

    connect(mPlayback, &Playback::frameChanged, this, [this](const QImage &img, std::int64_t frame) {
        if (!mVideo)
            return;
        mVideo->setFrame(img, frame, mPlayback->fps().frameToSeconds(frame));
        showTrack(frame);
    });
    connect(mPlayback, &Playback::playingChanged, this, [this](bool playing) {
        mPlay->setIcon(QIcon::fromTheme(playing ? QStringLiteral("media-playback-pause")
                                                : QStringLiteral("media-playback-start")));
        if (playing && !mPlayback->audioStatus().isEmpty())
            emit statusMessage(mPlayback->audioStatus());
        if (playing || !mDocument)
            return;
        // Stopped: the picture and the cursor's time readout agree again. Playing on to the
        // end of the utterance leaves the cursor there (as pausing does); a played
        // selection returns the picture to the cursor (as Praat returns its cursor).
        LabelSelection sel = mDocument->labels().selection();
        if (mPlayback->position() >= mPlayback->duration() - 1e-9) {
            sel.cursor = mPlayback->position();
            mDocument->labels().setSelection(sel);
        } else if (std::abs(mPlayback->position() - sel.cursor) > 1e-9) {
            mPlayback->seek(sel.cursor);
        }
    });
    connect(mPlayback, &Playback::mediaError, this, &Editor::statusMessage);
    keepWidgets({mToolBar, mSplitter});
    setDocument(nullptr);
}

LabellingEditor::~LabellingEditor() = default;

QString LabellingEditor::name() const
{
    return tr("Labelling");
}

QWidget *LabellingEditor::widget() const
{
    return mSplitter;
}

QList<QToolBar *> LabellingEditor::toolBars() const
{
    return {mToolBar};
}

void LabellingEditor::setDocument(ProjectDocument *document)
{
    for (const auto &c : std::as_const(mConnections))
        disconnect(c);
    mConnections.clear();
    mPlayback->unload();
    delete mTimeline;
    delete mVideo;
    mTimeline = nullptr;
    mVideo = new VideoView(mSplitter);
    mSplitter->addWidget(mVideo);
    mDocument = document;
    for (QAction *a : std::as_const(mDocumentActions))
        a->setEnabled(document != nullptr);
    mUtteranceBox->setEnabled(document != nullptr);
    updateGesturesAction();
    if (!document) {
        mVideo->setPlaceholder(tr("No project is open."));
        mUtteranceBox->clear();
        return;
    }
    mTimeline = new TimelineView(document, mPlayback, mSplitter);
    mTimeline->setSnapToFrames(mSnap->isChecked());
    mTimeline->setShowGestures(mGestures->isChecked());
    mSplitter->addWidget(mTimeline);
    mSplitter->setStretchFactor(0, 3);
    mSplitter->setStretchFactor(1, 2);
    connect(mTimeline, &TimelineView::message, this, &Editor::statusMessage);
    connect(mTimeline, &TimelineView::playRequested, this,
            [this](double from, double to) { mPlayback->play(from, to); });
    mConnections << connect(&document->labels(), &LabelsFacet::currentUtteranceChanged, this, &LabellingEditor::showUtterance);
    mConnections << connect(&document->labels(), &LabelsFacet::utterancesChanged, this, &LabellingEditor::fillUtteranceBox);
    mConnections << connect(&document->labels(), &LabelsFacet::selectionChanged, this, [this] {
        // Scrubbing: the picture follows the cursor while nothing plays.
        if (mDocument && !mPlayback->isPlaying())
            mPlayback->seek(mDocument->labels().selection().cursor);
    });
    // A track made (or an annotation changed) in the landmarks editor shows at once.
    const auto refreshTrack = [this] {
        if (mVideo && mVideo->frameIndex() >= 0)
            showTrack(mVideo->frameIndex());
    };
    mConnections << connect(&document->models(), &ModelsFacet::tracksChanged, this, refreshTrack);
    mConnections << connect(&document->gestures(), &GesturesFacet::gesturesChanged, this,
                            &LabellingEditor::updateGesturesAction);
    // ProjectDocument::reload() re-reads the runs without a signal of the gestures facet.
    mConnections << connect(&document->labels(), &LabelsFacet::utterancesChanged, this,
                            &LabellingEditor::updateGesturesAction);
    mConnections << connect(&document->landmarks(), &LandmarksFacet::landmarksChanged, this, refreshTrack);
    fillUtteranceBox();
    showUtterance(document->labels().currentUtterance());
}

void LabellingEditor::fillUtteranceBox()
{
    mUtteranceBox->clear();
    if (!mDocument)
        return;
    for (const UtteranceSummary &u : mDocument->labels().utterances())
        mUtteranceBox->addItem(toQString(u.name), QVariant::fromValue(qint64(u.id)));
    mUtteranceBox->setCurrentIndex(mUtteranceBox->findData(QVariant::fromValue(qint64(mDocument->labels().currentUtterance()))));
}

void LabellingEditor::showUtterance(std::int64_t id)
{
    mUtteranceBox->setCurrentIndex(mUtteranceBox->findData(QVariant::fromValue(qint64(id))));
    const Utterance *u = (mDocument && id) ? mDocument->labels().utterance(id) : nullptr;
    if (!u) {
        mPlayback->unload();
        mVideo->setPlaceholder(tr("The project has no utterances yet. Import some in the corpus editor."));
        if (mTimeline)
            mTimeline->showUtterance(0);
        return;
    }
    mVideo->setPlaceholder(u->videoPath.empty() ? tr("This utterance has no video.") : tr("Loading video..."));
    mPlayback->load(*u);
    if (!mPlayback->hasVideo() && !u->videoPath.empty())
        mVideo->setPlaceholder(tr("The video %1 cannot be shown.").arg(toQString(u->videoPath)));
    mTimeline->showUtterance(id);
    const QImage first = mPlayback->frameAt(0);
    if (!first.isNull()) {
        mVideo->setFrame(first, 0, 0.0);
        showTrack(0);
    }
}

void LabellingEditor::updateGesturesAction()
{
    // No run, no tier, and a disabled toggle that says why.
    const bool any = mDocument && mDocument->gestures().run() != 0;
    mGestures->setEnabled(any);
    mGestures->setToolTip(
        any ? tr("Show the gestures of discovery run %1 under the tiers (read-only)").arg(mDocument->gestures().run())
            : tr("The project has no gestures yet: cut them with \"dvtool segment\" or "
                 "\"dvtool discover\""));
}

void LabellingEditor::showTrack(std::int64_t frame)
{
    // The frame's status and its tracked lips over the video.
    if (!mDocument || !mVideo)
        return;
    const std::int64_t utt = mDocument->labels().currentUtterance();
    const auto &track = mDocument->models().track(utt);
    const bool annotated = mDocument->landmarks().annotation(utt, frame) != nullptr;
    if (frame < 0 || frame >= std::int64_t(track.size())) {
        mVideo->setOverlay({}, {}, annotated ? tr("annotated") : QString());
        return;
    }
    const StoredTrackFrame &f = track[std::size_t(frame)];
    std::vector<QPolygonF> contours;
    for (const LandmarkContour &c : LandmarkScheme::lipsAndJaw34().contours()) {
        QPolygonF poly;
        for (int i : c.points)
            poly << QPointF(f.points[std::size_t(i)].x, f.points[std::size_t(i)].y);
        if (c.closed && !poly.isEmpty())
            poly << poly.front();
        contours.push_back(poly);
    }
    const QString status = annotated ? tr("annotated") : f.flagged ? tr("tracked, flagged") : tr("tracked");
    mVideo->setOverlay(contours, f.flagged ? QColor(255, 90, 40) : QColor(90, 255, 120), status);
}

void LabellingEditor::deactivate()
{
    mPlayback->pause();
}

void LabellingEditor::togglePlay()
{
    if (!mDocument)
        return;
    if (mPlayback->isPlaying()) {
        mPlayback->pause();
        LabelSelection sel = mDocument->labels().selection();
        sel.cursor = mPlayback->position();
        mDocument->labels().setSelection(sel);
        return;
    }
    mPlayback->play(mDocument->labels().selection().cursor);
}

void LabellingEditor::stepFrames(int frames)
{
    if (!mDocument || !mDocument->labels().utterance(mDocument->labels().currentUtterance()))
        return;
    mPlayback->pause();
    const TimeBase fps = mDocument->labels().utterance(mDocument->labels().currentUtterance())->fps;
    LabelSelection sel = mDocument->labels().selection();
    const std::int64_t frame = std::max<std::int64_t>(0, fps.nearestFrame(sel.cursor) + frames);
    sel.cursor = std::min(fps.frameToSeconds(frame), mPlayback->duration());
    mDocument->labels().setSelection(sel);
}

void LabellingEditor::exportLabels()
{
    if (!mDocument)
        return;
    const Utterance *u = mDocument->labels().utterance(mDocument->labels().currentUtterance());
    if (!u)
        return;
    QSettings settings;
    const QString dir
        = settings.value(QStringLiteral("labelling/exportFolder"), QFileInfo(mDocument->path()).absolutePath())
              .toString();
    QString selectedFilter;
    const QString path
        = QFileDialog::getSaveFileName(mSplitter, tr("Export Labels of %1").arg(toQString(u->name)),
                                       dir + QLatin1Char('/') + toQString(u->name) + QStringLiteral(".TextGrid"),
                                       mLabelIO->fileDialogFilter(true), &selectedFilter);
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("labelling/exportFolder"), QFileInfo(path).absolutePath());
    QString error;
    const QString media = toQString(u->videoPath.empty() ? u->audioPath : u->videoPath);
    if (!mLabelIO->write(path, QString(), u->tiers, QString(), toQString(u->name), media, &error))
        QMessageBox::warning(mSplitter, tr("Export Labels"), error);
    else
        emit statusMessage(tr("Wrote %1").arg(path));
}

bool LabellingEditor::play()
{
    if (!mDocument || !mDocument->labels().currentUtterance())
        return false;
    mPlayback->play(0);
    return true;
}

} // namespace dv
