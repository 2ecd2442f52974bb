#pragma once
// The labelling editor: frame-accurate video with audio playback, the waveform and the
// utterance's tiers on one time axis (TimelineView), for checking and correcting words
// and phones, with the read-only gestures of the newest discovery run under them.

#include "editor.h"

#include <cstdint>

class QAction;
class QComboBox;
class QSplitter;
class QToolBar;

namespace dv {

class LabelIO;
class Playback;
class TimelineView;
class VideoView;

class LabellingEditor : public Editor
{
    Q_OBJECT

public:
    explicit LabellingEditor(const LabelIO *labelIO, QObject *parent = nullptr);
    ~LabellingEditor() override;

    QString id() const override { return QStringLiteral("labelling"); }
    QString name() const override;
    QWidget *widget() const override;
    QList<QToolBar *> toolBars() const override;
    void setDocument(ProjectDocument *document) override;
    void deactivate() override;
    bool play() override;

    TimelineView *timeline() const { return mTimeline; }
    VideoView *videoView() const { return mVideo; }
    Playback *playback() const { return mPlayback; }
    QAction *snapAction() const { return mSnap; }
    // Shows or hides the gestures tier; disabled while the project has no discovery run.
    QAction *gesturesAction() const { return mGestures; }

private:
    void showUtterance(std::int64_t id);
    void togglePlay();
    void stepFrames(int frames);
    void exportLabels();
    void fillUtteranceBox();
    void showTrack(std::int64_t frame);
    void updateGesturesAction();

    const LabelIO *mLabelIO;
    ProjectDocument *mDocument = nullptr;
    Playback *mPlayback;
    QSplitter *mSplitter;
    VideoView *mVideo = nullptr;
    TimelineView *mTimeline = nullptr;
    QToolBar *mToolBar;
    QComboBox *mUtteranceBox;
    QAction *mPlay;
    QAction *mSnap;
    QAction *mGestures;
    QList<QAction *> mDocumentActions;
    QList<QMetaObject::Connection> mConnections;
};

} // namespace dv
