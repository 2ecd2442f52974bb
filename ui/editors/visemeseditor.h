#pragma once
// The Visemes editor (§4.3-4.5): the knee plot of the sweep over k (figure 5; click a k
// to cluster into that many visemes, as a background job), the cluster browser (a grid of
// the visemes, each its median gesture animated through the appearance model), a
// viseme's members (play any of them from its own video with its phones), its
// phone-string histogram, a phone's spread over the visemes (figure 6) and the phones a
// gesture spans (figure 7). Merging, splitting, moving a gesture and naming a viseme are
// undoable edits of the current version. A project without a viseme model gets a page
// that says so and runs the discovery.

#include "editor.h"

#include <QImage>

#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

class QAction;
class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QScrollArea;
class QSpinBox;
class QSplitter;
class QStackedWidget;
class QTabWidget;
class QTableWidget;
class QToolBar;

namespace dv {

class BarChart;
class KneePlot;
class PhoneStrip;
class Playback;
class VideoView;
class VisemeCharts;
class VisemeGrid;

class VisemesEditor : public Editor
{
    Q_OBJECT

public:
    explicit VisemesEditor(QObject *parent = nullptr);
    ~VisemesEditor() override;

    QString id() const override { return QStringLiteral("visemes"); }
    QString name() const override;
    QWidget *widget() const override;
    QList<QToolBar *> toolBars() const override;
    void setDocument(ProjectDocument *document) override;
    void activate() override;
    void deactivate() override;

    // What the buttons do; each returns whether it was done (a refusal or failure is shown
    // in the status bar and the editor's message line).
    // Clusters the current run into k visemes (background job) and makes it current.
    bool chooseK(int k);
    // Runs the discovery with the empty page's range (background job).
    bool discover();
    bool mergeSelected();
    bool splitSelected();
    // Moves the member selected in the table to viseme `to`.
    bool moveSelectedMember(int to);
    bool renameShown(const QString &name);
    // Shows viseme v's members and phone strings (-1: none).
    void showViseme(int v);
    int shownViseme() const { return mShown; }
    // Plays the member selected in the table from its own video.
    bool playMember();

    // How the editor names viseme v: "V<v + 1>", and its name after it when it has one.
    QString visemeTitle(int v) const;

    // For tests and screenshots.
    KneePlot *kneePlot() const { return mKnee; }
    VisemeGrid *grid() const { return mGrid; }
    QScrollArea *gridScroll() const { return mGridScroll; }
    QTableWidget *members() const { return mMembers; }
    VideoView *video() const { return mVideo; }
    PhoneStrip *phoneStrip() const { return mPhones; }
    Playback *playback() const { return mPlayback; }
    QTabWidget *tabs() const { return mTabs; }
    VisemeCharts *charts() const { return mCharts; }
    QStackedWidget *pages() const { return mStack; }
    QPushButton *discoverButton() const { return mDiscover; }
    QPushButton *playButton() const { return mPlay; }
    QPushButton *moveButton() const { return mMoveButton; }
    QComboBox *moveTarget() const { return mMoveTarget; }
    QLineEdit *nameEdit() const { return mName; }
    QAction *mergeAction() const { return mMerge; }
    QAction *splitAction() const { return mSplit; }
    QComboBox *versionBox() const { return mVersions; }
    QSpinBox *sweepFirst() const { return mSweepFirst; }
    QSpinBox *sweepLast() const { return mSweepLast; }
    QSpinBox *sweepStep() const { return mSweepStep; }
    QString emptyPageText() const;
    QString message() const;

private:
    void buildEmptyPage();
    void buildMainPage();
    void refresh();
    void refreshGrid();
    void refreshMembers();
    void updateActions();
    void showMember(int row);
    void showMessage(const QString &text, bool error);
    // The median gesture's frames drawn through the tracking model (cached by gesture).
    const std::vector<QImage> &thumbnail(int viseme);

    ProjectDocument *mDocument = nullptr;
    QWidget *mOuter = nullptr; // the message line over the pages
    QStackedWidget *mStack;
    QToolBar *mToolBar;
    QComboBox *mVersions;
    QAction *mMerge;
    QAction *mSplit;
    QLabel *mMessage;

    // The empty page.
    QLabel *mEmptyText;
    QSpinBox *mSweepFirst;
    QSpinBox *mSweepLast;
    QSpinBox *mSweepStep;
    QComboBox *mMethod;
    QPushButton *mDiscover;

    // The main page.
    QSplitter *mSplitter;
    KneePlot *mKnee;
    QLabel *mKneeInfo;
    QSpinBox *mK;
    QPushButton *mCluster;
    QLabel *mGridInfo;
    VisemeGrid *mGrid;
    QScrollArea *mGridScroll;
    QTabWidget *mTabs;
    QLabel *mVisemeInfo;
    QLineEdit *mName;
    QPushButton *mRename;
    QTableWidget *mMembers;
    VideoView *mVideo;
    PhoneStrip *mPhones;
    QPushButton *mPlay;
    QCheckBox *mContext;
    QComboBox *mMoveTarget;
    QPushButton *mMoveButton;
    VisemeCharts *mCharts;

    Playback *mPlayback;
    std::int64_t mLoadedUtterance = 0;
    int mShown = -1;
    // Thumbnails by (utterance, first frame, end frame) of the median gesture, for one
    // tracking model.
    std::int64_t mThumbModel = 0;
    std::map<std::tuple<std::string, std::int64_t, std::int64_t>, std::vector<QImage>> mThumbnails;
    QList<QMetaObject::Connection> mConnections;
};

} // namespace dv
