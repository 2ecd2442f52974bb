#include "visemeseditor.h"

#include "commands/visemecommands.h"
#include "document/gesturesfacet.h"
#include "document/labelsfacet.h"
#include "document/modelsfacet.h"
#include "document/projectdocument.h"
#include "document/visemesfacet.h"
#include "dv/core/error.h"
#include "dv/gestures/segmentation.h"
#include "dv/plugin/qtconvert.h"
#include "dv/visemes/curation.h"
#include "editors/visemecharts.h"
#include "media/playback.h"
#include "widgets/kneeplot.h"
#include "widgets/phonestrip.h"
#include "widgets/videoview.h"
#include "widgets/visemegrid.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QSplitter>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace dv {

namespace {

constexpr int kThumbWidth = 120;
constexpr int kThumbHeight = 90;
// Played "with context", and shown in the phone strip: this much of the utterance before
// and after the gesture.
constexpr double kContextSeconds = 0.35;

QString joinPhones(const std::vector<std::string> &phones)
{
    QStringList out;
    for (const std::string &p : phones)
        out << toQString(p);
    return out.join(QLatin1Char(' '));
}

QLabel *wrapped(const QString &text = {})
{
    auto *l = new QLabel(text);
    l->setWordWrap(true);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return l;
}

} // namespace

VisemesEditor::VisemesEditor(QObject *parent)
    : Editor(parent)
    , mStack(new QStackedWidget)
    , mToolBar(new QToolBar(tr("Visemes")))
    , mVersions(new QComboBox)
    , mMessage(wrapped())
    , mEmptyText(wrapped())
    , mSweepFirst(new QSpinBox)
    , mSweepLast(new QSpinBox)
    , mSweepStep(new QSpinBox)
    , mMethod(new QComboBox)
    , mDiscover(new QPushButton(tr("&Discover Visemes")))
    , mSplitter(new QSplitter(Qt::Horizontal))
    , mKnee(new KneePlot)
    , mKneeInfo(wrapped())
    , mK(new QSpinBox)
    , mCluster(new QPushButton(tr("&Cluster")))
    , mGridInfo(wrapped())
    , mGrid(new VisemeGrid)
    , mGridScroll(new QScrollArea)
    , mTabs(new QTabWidget)
    , mVisemeInfo(wrapped())
    , mName(new QLineEdit)
    , mRename(new QPushButton(tr("&Rename")))
    , mMembers(new QTableWidget(0, 4))
    , mVideo(new VideoView)
    , mPhones(new PhoneStrip)
    , mPlay(new QPushButton(tr("&Play Member")))
    , mContext(new QCheckBox(tr("With context")))
    , mMoveTarget(new QComboBox)
    , mMoveButton(new QPushButton(tr("&Move")))
    , mCharts(new VisemeCharts([this](int v) { return visemeTitle(v); }, this))
    , mPlayback(new Playback(this))
{
    mToolBar->setObjectName(QStringLiteral("visemesToolBar"));
    mToolBar->addWidget(new QLabel(tr("Model version: ")));
    mVersions->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    mVersions->setToolTip(tr("The viseme model in use; choosing another is an undoable step"));
    mToolBar->addWidget(mVersions);
    connect(mVersions, &QComboBox::activated, this, [this](int index) {
        if (!mDocument)
            return;
        const std::int64_t to = mVersions->itemData(index).toLongLong();
        const StoredVisemeVersion *cur = mDocument->visemes().current();
        const std::int64_t from = cur ? cur->id : 0;
        if (to == from || to == 0)
            return;
        mDocument->undoStack()->push(
            new ChooseVisemeVersion(mDocument, from, to, tr("Choose Viseme Model Version %1").arg(to)));
    });
    mToolBar->addSeparator();
    mMerge = mToolBar->addAction(QIcon::fromTheme(QStringLiteral("merge")), tr("Merge"));
    mMerge->setToolTip(tr("Merge the two selected visemes into the one with the lower number (Ctrl+click selects "
                          "a second viseme)"));
    mMerge->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
    mMerge->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(mMerge, &QAction::triggered, this, [this] { mergeSelected(); });
    mSplit = mToolBar->addAction(QIcon::fromTheme(QStringLiteral("split")), tr("Split"));
    mSplit->setToolTip(tr("Split the selected viseme in two by re-clustering its gestures (2-means)"));
    mSplit->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    mSplit->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(mSplit, &QAction::triggered, this, [this] { splitSelected(); });

    buildEmptyPage();
    buildMainPage();
    mSplitter->addAction(mMerge);
    mSplitter->addAction(mSplit);

    auto *outer = new QWidget;
    auto *outerLayout = new QVBoxLayout(outer);
    outerLayout->setContentsMargins(0, 0, 0, 0);
    mMessage->setContentsMargins(8, 4, 8, 0);
    mMessage->hide();
    outerLayout->addWidget(mMessage);
    outerLayout->addWidget(mStack, 1);
    mStack->setObjectName(QStringLiteral("visemesEditor"));

    connect(mPlayback, &Playback::frameChanged, this, [this](const QImage &image, std::int64_t frame) {
        mVideo->setFrame(image, frame, mPlayback->fps().frameToSeconds(frame));
    });
    connect(mPlayback, &Playback::positionChanged, mPhones, &PhoneStrip::setPosition);
    connect(mPlayback, &Playback::mediaError, this, &Editor::statusMessage);
    keepWidgets({mToolBar, outer});
    mOuter = outer;
    setDocument(nullptr);
}

VisemesEditor::~VisemesEditor() = default;

QString VisemesEditor::name() const
{
    return tr("Visemes");
}

QWidget *VisemesEditor::widget() const
{
    return mOuter;
}

QList<QToolBar *> VisemesEditor::toolBars() const
{
    return {mToolBar};
}

void VisemesEditor::buildEmptyPage()
{
    auto *page = new QWidget;
    auto *outer = new QHBoxLayout(page);
    auto *column = new QWidget;
    column->setMaximumWidth(760); // lines a person can read, not the window's width
    outer->addWidget(column, 1, Qt::AlignLeft);
    auto *layout = new QVBoxLayout(column);
    layout->setContentsMargins(24, 24, 24, 24);
    mEmptyText->setTextFormat(Qt::RichText);
    layout->addWidget(mEmptyText);
    auto *box = new QGroupBox(tr("Discovery"));
    auto *form = new QFormLayout(box);
    const visemes::SweepOptions defaults;
    for (QSpinBox *s : {mSweepFirst, mSweepLast, mSweepStep})
        s->setRange(1, 100000);
    mSweepFirst->setRange(2, 100000);
    mSweepFirst->setValue(defaults.first);
    mSweepLast->setValue(defaults.last);
    mSweepStep->setValue(defaults.step);
    mSweepFirst->setToolTip(tr("The sweep's smallest number of visemes (the paper: 40)"));
    mSweepLast->setToolTip(tr("The sweep's largest number of visemes (the paper: 600). The default range ends "
                              "where visemes would hold 4 gestures on average; a range you type ends below the "
                              "number of gestures"));
    mSweepStep->setToolTip(tr("The step of k (the paper: 5)"));
    auto *range = new QHBoxLayout;
    range->addWidget(mSweepFirst);
    range->addWidget(new QLabel(tr("to")));
    range->addWidget(mSweepLast);
    range->addWidget(new QLabel(tr("in steps of")));
    range->addWidget(mSweepStep);
    range->addStretch(1);
    form->addRow(tr("Sweep k from:"), range);
    mMethod->addItem(tr("kNN graph + METIS (the paper's graph method)"), int(visemes::ClusterMethod::Graph));
    mMethod->addItem(tr("k-means++ (baseline)"), int(visemes::ClusterMethod::KMeans));
    form->addRow(tr("Clustering:"), mMethod);
    form->addRow(mDiscover);
    mDiscover->setToolTip(tr("Segment, compute the super-features, sweep k and cluster at the knee, in the "
                             "background (as 'dvtool discover')"));
    connect(mDiscover, &QPushButton::clicked, this, [this] { discover(); });
    layout->addWidget(box);
    layout->addStretch(1);
    mStack->addWidget(page);
}

void VisemesEditor::buildMainPage()
{
    // Left: the knee plot over the cluster browser.
    auto *kneeBox = new QGroupBox(tr("Number of visemes (figure 5)"));
    auto *kneeLayout = new QVBoxLayout(kneeBox);
    kneeLayout->addWidget(mKnee, 1);
    auto *kRow = new QHBoxLayout;
    kRow->addWidget(new QLabel(tr("Cluster into")));
    mK->setRange(2, 2);
    mK->setToolTip(tr("Any number of visemes, also one the sweep did not measure"));
    kRow->addWidget(mK);
    kRow->addWidget(new QLabel(tr("visemes")));
    kRow->addWidget(mCluster);
    kRow->addSpacing(12);
    kRow->addWidget(mKneeInfo, 1);
    kneeLayout->addLayout(kRow);
    connect(mKnee, &KneePlot::kClicked, this, [this](int k) { chooseK(k); });
    connect(mCluster, &QPushButton::clicked, this, [this] { chooseK(mK->value()); });

    auto *gridBox = new QGroupBox(tr("Visemes: each one's median gesture"));
    auto *gridLayout = new QVBoxLayout(gridBox);
    gridLayout->addWidget(mGridInfo);
    mGridScroll->setWidgetResizable(true);
    mGridScroll->setWidget(mGrid);
    mGridScroll->setMinimumHeight(mGrid->cellSize().height() + 24);
    gridLayout->addWidget(mGridScroll, 1);
    connect(mGrid, &VisemeGrid::selectionChanged, this, [this] {
        const QList<int> &sel = mGrid->selection();
        if (!sel.isEmpty()) {
            showViseme(sel.back());
            mGridScroll->ensureVisible(mGrid->cellRect(sel.back()).center().x(),
                                       mGrid->cellRect(sel.back()).center().y(), 0, mGrid->cellSize().height() / 2);
        }
        updateActions();
    });
    connect(mGrid, &VisemeGrid::activated, this, [this](int v) {
        showViseme(v);
        mTabs->setCurrentIndex(0);
    });

    auto *left = new QSplitter(Qt::Vertical);
    left->addWidget(kneeBox);
    left->addWidget(gridBox);
    left->setStretchFactor(0, 2);
    left->setStretchFactor(1, 3);
    left->setChildrenCollapsible(false);

    // Right: the shown viseme's members, and the statistics.
    auto *membersPage = new QWidget;
    auto *m = new QVBoxLayout(membersPage);
    // Room for the statistics' lines, which the table and the video would squeeze away.
    mVisemeInfo->setMinimumHeight(3 * mVisemeInfo->fontMetrics().lineSpacing() + 4);
    mVisemeInfo->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    m->addWidget(mVisemeInfo);
    auto *nameRow = new QHBoxLayout;
    nameRow->addWidget(new QLabel(tr("Name:")));
    mName->setPlaceholderText(tr("a name for this viseme"));
    mName->setClearButtonEnabled(true);
    nameRow->addWidget(mName, 1);
    nameRow->addWidget(mRename);
    m->addLayout(nameRow);
    connect(mName, &QLineEdit::returnPressed, this, [this] { renameShown(mName->text()); });
    connect(mRename, &QPushButton::clicked, this, [this] { renameShown(mName->text()); });
    mMembers->setHorizontalHeaderLabels({tr("Utterance"), tr("Frames"), tr("Length"), tr("Phones")});
    mMembers->verticalHeader()->hide();
    mMembers->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mMembers->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mMembers->horizontalHeader()->setStretchLastSection(true);
    mMembers->setSelectionBehavior(QAbstractItemView::SelectRows);
    mMembers->setSelectionMode(QAbstractItemView::SingleSelection);
    mMembers->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mMembers->setAlternatingRowColors(true);
    mMembers->setToolTip(tr("The gestures of the viseme; the median gesture in bold. Double-click plays one."));
    connect(mMembers, &QTableWidget::currentCellChanged, this, [this](int row) {
        showMember(row);
        updateActions();
    });
    connect(mMembers, &QTableWidget::cellDoubleClicked, this, [this] { playMember(); });
    m->addWidget(mMembers, 1);
    mVideo->setMinimumSize(240, 180);
    m->addWidget(mVideo, 1);
    m->addWidget(mPhones);
    auto *playRow = new QHBoxLayout;
    mPlay->setIcon(QIcon::fromTheme(QStringLiteral("media-playback-start")));
    mPlay->setToolTip(tr("Play the selected gesture from its own video"));
    connect(mPlay, &QPushButton::clicked, this, [this] { playMember(); });
    playRow->addWidget(mPlay);
    mContext->setToolTip(tr("Play a moment of the utterance before and after the gesture too"));
    playRow->addWidget(mContext);
    playRow->addStretch(1);
    playRow->addWidget(new QLabel(tr("Move to:")));
    mMoveTarget->setToolTip(tr("The viseme the selected gesture goes to"));
    mMoveTarget->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    playRow->addWidget(mMoveTarget);
    mMoveButton->setToolTip(tr("Move the selected gesture to that viseme"));
    connect(mMoveButton, &QPushButton::clicked, this, [this] {
        moveSelectedMember(mMoveTarget->currentData().isValid() ? mMoveTarget->currentData().toInt() : -1);
    });
    playRow->addWidget(mMoveButton);
    m->addLayout(playRow);

    mTabs->addTab(membersPage, tr("Members"));
    mTabs->addTab(mCharts->phoneStringsPage(), tr("Phone Strings"));
    mTabs->setTabToolTip(1, tr("The phone strings the viseme's gestures span, with their counts"));
    mTabs->addTab(mCharts->spreadPage(), tr("Spread (fig. 6)"));
    mTabs->setTabToolTip(2, tr("One phone's spread over the visemes, like the paper's figure 6"));
    mTabs->addTab(mCharts->phonesPerGesturePage(), tr("Span (fig. 7)"));
    mTabs->setTabToolTip(3, tr("How many phones a gesture spans, like the paper's figure 7"));
    connect(mCharts, &VisemeCharts::visemeClicked, this, [this](int v) { mGrid->setSelection({v}); });

    mSplitter->addWidget(left);
    mSplitter->addWidget(mTabs);
    mSplitter->setStretchFactor(0, 3);
    mSplitter->setStretchFactor(1, 2);
    mSplitter->setChildrenCollapsible(false);
    mStack->addWidget(mSplitter);
}

void VisemesEditor::setDocument(ProjectDocument *document)
{
    for (const auto &c : std::as_const(mConnections))
        disconnect(c);
    mConnections.clear();
    mPlayback->unload();
    mLoadedUtterance = 0;
    mVideo->setPlaceholder(tr("Choose a member to see it"));
    mPhones->clear();
    mThumbnails.clear();
    mThumbModel = 0;
    mShown = -1;
    mDocument = document;
    if (document) {
        mConnections << connect(&document->visemes(), &VisemesFacet::modelChanged, this, &VisemesEditor::refresh);
        mConnections << connect(document, &ProjectDocument::busyChanged, this, &VisemesEditor::updateActions);
        // An import or tracking again may change what the browser draws from.
        const auto reread = [this] {
            mThumbnails.clear();
            mDocument->visemes().reload();
            refresh();
        };
        mConnections << connect(&document->labels(), &LabelsFacet::utterancesChanged, this, reread);
        mConnections << connect(&document->models(), &ModelsFacet::tracksChanged, this, reread);
    }
    showMessage({}, false);
    refresh();
}

void VisemesEditor::activate()
{
    refresh();
    mGrid->setAnimating(true);
}

void VisemesEditor::deactivate()
{
    mPlayback->pause();
    mGrid->setAnimating(false);
}

QString VisemesEditor::visemeTitle(int v) const
{
    const visemes::VisemeModel *m = mDocument ? mDocument->visemes().model() : nullptr;
    const QString number = tr("V%1").arg(v + 1);
    if (!m || v < 0 || v >= m->visemeCount() || m->name(v).empty())
        return number;
    return tr("%1 \u201c%2\u201d").arg(number, toQString(m->name(v)));
}

QString VisemesEditor::emptyPageText() const
{
    return mEmptyText->text();
}

QString VisemesEditor::message() const
{
    return mMessage->isVisible() ? mMessage->text() : QString();
}

void VisemesEditor::showMessage(const QString &text, bool error)
{
    mMessage->setVisible(!text.isEmpty());
    mMessage->setStyleSheet(error ? QStringLiteral("color: #b02818") : QString());
    mMessage->setText(text);
    if (!text.isEmpty())
        emit statusMessage(text);
}

void VisemesEditor::refresh()
{
    // The versions in the toolbar.
    {
        const QSignalBlocker block(mVersions);
        mVersions->clear();
        if (mDocument)
            for (const StoredVisemeVersion &v : mDocument->visemes().versions()) {
                mVersions->addItem(tr("%1: %n visemes by %2, discovery run %3", nullptr, v.visemes)
                                       .arg(v.id)
                                       .arg(toQString(v.method))
                                       .arg(v.gestureRun),
                                   qint64(v.id));
                if (v.current)
                    mVersions->setCurrentIndex(mVersions->count() - 1);
            }
        if (mDocument && !mDocument->visemes().current())
            mVersions->setCurrentIndex(-1);
    }
    const visemes::VisemeModel *m = mDocument ? mDocument->visemes().model() : nullptr;
    if (!m) {
        mStack->setCurrentIndex(0);
        QString text;
        if (!mDocument)
            text = tr("No project is open.");
        else if (!mDocument->visemes().modelError().isEmpty())
            text = tr("<b>The current viseme model cannot be used.</b> %1<br>Choose another version in the toolbar, "
                      "or discover the visemes again.")
                       .arg(mDocument->visemes().modelError().toHtmlEscaped());
        else if (!mDocument->visemes().versions().empty())
            text = tr("<b>No viseme model version is current.</b> Choose one in the toolbar, or discover the "
                      "visemes again.");
        else
            text = tr("<p><b>This project has no dynamic visemes yet.</b></p>"
                      "<p>Discovery cuts every tracked utterance into visual gestures at the minima of the speed of "
                      "its AAM parameters (§4.2), trains a background HMM and computes each gesture's super-feature "
                      "(§4.3), sweeps the number of visemes k, and clusters the gestures at the knee of the sweep "
                      "(§4.4). It runs in the background and can be cancelled; on the command line it is "
                      "<tt>dvtool discover PROJECT</tt>.</p>"
                      "<p>The utterances must be tracked first: build an appearance model in the Model editor and "
                      "track in the Landmarks editor.</p>");
        mEmptyText->setText(text);
        mPlayback->pause();
        // Nothing may keep pointing into a model that is gone.
        mShown = -1;
        mCharts->setModel(nullptr, -1);
        {
            const QSignalBlocker block(mGrid);
            mGrid->setCells({});
        }
        refreshMembers();
        updateActions();
        return;
    }
    mStack->setCurrentIndex(1);
    if (mShown >= m->visemeCount() || (mShown >= 0 && m->viseme(mShown).members.empty()))
        mShown = -1;

    // The knee plot.
    const StoredVisemeVersion *cur = mDocument->visemes().current();
    const StoredSweep *sweep = mDocument->visemes().sweep();
    std::vector<KneePlot::Point> points;
    if (sweep)
        for (const visemes::SweepPoint &p : sweep->points)
            points.push_back({p.k, p.dm, p.dn, p.dmScaled, p.dnScaled});
    mKnee->setSweep(std::move(points), sweep ? sweep->kneeK : 0);
    mKnee->setChosenK(cur->visemes);
    mKnee->setPlaceholder(tr("No sweep of k is stored for this discovery run. Run 'dvtool cluster PROJECT --sweep "
                             "40:600:5', or discover again, to see the knee."));
    mK->setRange(2, std::max(2, int(m->gestureCount()) - 1));
    mK->setValue(cur->visemes);
    QString info = tr("Current model: k = %1 by %2.").arg(cur->visemes).arg(toQString(cur->method));
    if (sweep)
        info += QLatin1Char(' ') + tr("The sweep's knee: k = %1 (Kneedle on Dm, or on Dn when Dm has none).").arg(sweep->kneeK);
    mKneeInfo->setText(info);

    // The charts first: the grid's selection, kept across the new cells, shows a viseme in them.
    mCharts->setModel(m, mShown);
    refreshGrid();
    // Something to look at from the start: the first viseme.
    if (mShown < 0 && !mGrid->cells().empty()) {
        const QSignalBlocker block(mGrid);
        mShown = mGrid->cells().front().viseme;
        mGrid->setSelection({mShown});
    }
    refreshMembers();
    mCharts->setShownViseme(mShown);
    updateActions();
}

const std::vector<QImage> &VisemesEditor::thumbnail(int viseme)
{
    static const std::vector<QImage> kNone;
    VisemesFacet &facet = mDocument->visemes();
    const visemes::VisemeModel *m = facet.model();
    const aam::AamModel *aam = facet.trackModel();
    const StoredVisemeVersion *cur = facet.current();
    if (!m || !aam || !cur || m->viseme(viseme).medoid < 0)
        return kNone;
    if (mThumbModel != cur->trackModel) {
        mThumbnails.clear();
        mThumbModel = cur->trackModel;
    }
    const visemes::GestureInfo &g = m->gesture(std::size_t(m->viseme(viseme).medoid));
    const auto key = std::make_tuple(g.utterance, g.firstFrame, g.endFrame);
    auto it = mThumbnails.find(key);
    if (it != mThumbnails.end())
        return it->second;
    // The median gesture's c(t), frame by frame, through the model (eq 3), as the model
    // editor's explorer renders an instance.
    std::vector<QImage> frames;
    const std::vector<StoredTrackFrame> &track = facet.track(g.utterance);
    for (const StoredTrackFrame &f : track) {
        if (f.frame < g.firstFrame || f.frame >= g.endFrame || f.params.empty())
            continue;
        try {
            const Image img = aam->render(aam->split(f.params), kThumbWidth, kThumbHeight);
            frames.push_back(
                QImage(img.pixels.data(), img.width, img.height, img.width * 3, QImage::Format_RGB888).copy());
        } catch (const Error &e) {
            emit statusMessage(toQString(e.what()));
            break;
        }
    }
    return mThumbnails.emplace(key, std::move(frames)).first->second;
}

void VisemesEditor::refreshGrid()
{
    const visemes::VisemeModel *m = mDocument->visemes().model();
    std::vector<VisemeGrid::Cell> cells;
    for (int v = 0; v < m->visemeCount(); ++v) {
        const visemes::Viseme &x = m->viseme(v);
        if (x.members.empty())
            continue; // merged away: kept in place, not shown
        cells.push_back({v, visemeTitle(v), tr("%n gesture(s)", nullptr, int(x.members.size())), thumbnail(v)});
    }
    mGrid->setCells(std::move(cells));
    const int empty = m->visemeCount() - m->nonEmptyVisemeCount();
    QString info = tr("%n visemes of %1 gestures.", nullptr, m->nonEmptyVisemeCount()).arg(m->gestureCount());
    if (empty > 0)
        info += QLatin1Char(' ') + tr("(%n empty, not shown.)", nullptr, empty);
    info += QLatin1Char(' ') + tr("Click one to see its members; Ctrl+click a second to merge them.");
    mGridInfo->setText(info);
}

void VisemesEditor::showViseme(int v)
{
    const visemes::VisemeModel *m = mDocument ? mDocument->visemes().model() : nullptr;
    mShown = m && v >= 0 && v < m->visemeCount() ? v : -1;
    refreshMembers();
    mCharts->setShownViseme(mShown);
    updateActions();
}

void VisemesEditor::refreshMembers()
{
    const visemes::VisemeModel *m = mDocument ? mDocument->visemes().model() : nullptr;
    const QSignalBlocker block(mMembers);
    const int keepRow = mMembers->currentRow();
    const std::int32_t keepGesture
        = keepRow >= 0 && mMembers->item(keepRow, 0) ? mMembers->item(keepRow, 0)->data(Qt::UserRole).toInt() : -1;
    mMembers->setRowCount(0);
    mMoveTarget->clear();
    if (!m || mShown < 0) {
        mVisemeInfo->setText(tr("Choose a viseme in the grid."));
        mName->clear();
        mPhones->clear();
        return;
    }
    const visemes::Viseme &v = m->viseme(mShown);
    {
        const QSignalBlocker blockName(mName);
        mName->setText(toQString(m->name(mShown)));
    }
    QString info
        = tr("<b>%1</b>: %n gesture(s)", nullptr, int(v.members.size())).arg(visemeTitle(mShown).toHtmlEscaped());
    if (!v.members.empty()) {
        info += tr(", %1 \u00b1 %2 frames (%3 to %4, median %5)")
                    .arg(v.meanFrames, 0, 'f', 1)
                    .arg(v.sdFrames, 0, 'f', 1)
                    .arg(v.minFrames)
                    .arg(v.maxFrames)
                    .arg(v.medianFrames);
        // The likeliest phones, Pr(phone | viseme).
        std::vector<std::pair<double, std::string>> phones;
        for (const std::string &p : m->phones())
            if (const double pr = m->phoneGivenViseme(p, mShown); pr > 0)
                phones.emplace_back(pr, p);
        std::sort(phones.begin(), phones.end(), [](const auto &a, const auto &b) { return a.first > b.first; });
        QStringList top;
        for (std::size_t i = 0; i < std::min<std::size_t>(5, phones.size()); ++i)
            top << tr("%1 %2%").arg(toQString(phones[i].second)).arg(100 * phones[i].first, 0, 'f', 0);
        info += QStringLiteral("<br>")
            + tr("Pr(phone | viseme): %1").arg(top.join(QStringLiteral(", ")).toHtmlEscaped());
    }
    mVisemeInfo->setText(info);
    int select = v.members.empty() ? -1 : 0;
    for (std::int32_t g : v.members) {
        const visemes::GestureInfo &gi = m->gesture(std::size_t(g));
        const int row = mMembers->rowCount();
        mMembers->insertRow(row);
        auto *utt = new QTableWidgetItem(toQString(gi.utterance));
        utt->setData(Qt::UserRole, g);
        mMembers->setItem(row, 0, utt);
        mMembers->setItem(row, 1, new QTableWidgetItem(tr("%1\u2013%2").arg(gi.firstFrame).arg(gi.endFrame - 1)));
        mMembers->setItem(row, 2, new QTableWidgetItem(QString::number(gi.endFrame - gi.firstFrame)));
        mMembers->setItem(row, 3, new QTableWidgetItem(joinPhones(gi.phones)));
        if (g == v.medoid)
            for (int c = 0; c < 4; ++c) {
                QFont f = mMembers->item(row, c)->font();
                f.setBold(true);
                mMembers->item(row, c)->setFont(f);
                mMembers->item(row, c)->setToolTip(tr("The median gesture: the viseme's thumbnail"));
            }
        if (g == keepGesture)
            select = row;
    }
    for (int t = 0; t < m->visemeCount(); ++t)
        if (t != mShown && !m->viseme(t).members.empty())
            mMoveTarget->addItem(tr("%1 (%2)").arg(visemeTitle(t)).arg(m->viseme(t).members.size()), t);
    mMembers->setCurrentCell(select, 0);
    showMember(select);
}

void VisemesEditor::showMember(int row)
{
    const visemes::VisemeModel *m = mDocument ? mDocument->visemes().model() : nullptr;
    if (!m || row < 0 || !mMembers->item(row, 0)) {
        mPhones->clear();
        return;
    }
    const visemes::GestureInfo &g = m->gesture(std::size_t(mMembers->item(row, 0)->data(Qt::UserRole).toInt()));
    const std::int64_t id = mDocument->visemes().utteranceId(g.utterance);
    const Utterance *u = id ? mDocument->labels().utterance(id) : nullptr;
    if (!u) {
        mPhones->clear();
        mVideo->setPlaceholder(tr("The utterance %1 is no longer in the project").arg(toQString(g.utterance)));
        return;
    }
    mPlayback->pause();
    if (id != mLoadedUtterance) {
        mPlayback->load(*u);
        mLoadedUtterance = id;
        if (!mPlayback->hasVideo())
            mVideo->setPlaceholder(tr("%1 has no video").arg(toQString(u->name)));
    }
    // Its phones, and those around it for context.
    const double start = u->fps.frameToSeconds(g.firstFrame), end = u->fps.frameToSeconds(g.endFrame);
    const double from = std::max(0.0, start - kContextSeconds), to = std::min(u->duration, end + kContextSeconds);
    std::vector<PhoneStrip::Phone> phones;
    const int tier = u->tiers.phonesTier();
    if (tier >= 0) {
        const Tier &t = u->tiers.tiers[std::size_t(tier)];
        const gestures::Gesture span{int(g.firstFrame), int(g.endFrame), false};
        const std::vector<int> inside = gestures::overlappedPhones(span, t, u->fps);
        for (int i = 0; i < int(t.intervals.size()); ++i) {
            const Interval &iv = t.intervals[std::size_t(i)];
            if (iv.end <= from || iv.start >= to || iv.label.empty())
                continue;
            phones.push_back(
                {toQString(iv.label), iv.start, iv.end, std::find(inside.begin(), inside.end(), i) != inside.end()});
        }
    }
    mPhones->setPhones(std::move(phones), from, to, start, end);
    // The gesture's first frame (its middle, safely inside it).
    mPlayback->seek(u->fps.frameToSeconds(g.firstFrame) + 0.5 * u->fps.frameDuration());
}

bool VisemesEditor::playMember()
{
    const visemes::VisemeModel *m = mDocument ? mDocument->visemes().model() : nullptr;
    const int row = mMembers->currentRow();
    if (!m || row < 0 || !mPlayback->hasVideo())
        return false;
    const visemes::GestureInfo &g = m->gesture(std::size_t(mMembers->item(row, 0)->data(Qt::UserRole).toInt()));
    const TimeBase fps = mPlayback->fps();
    double from = fps.frameToSeconds(g.firstFrame);
    // Stop inside the last frame, so the picture stays on it.
    double to = fps.frameToSeconds(g.endFrame) - 0.01 * fps.frameDuration();
    if (mContext->isChecked()) {
        from = std::max(0.0, from - kContextSeconds);
        to = std::min(mPlayback->duration(), to + kContextSeconds);
    }
    mPlayback->play(from, to);
    if (!mPlayback->audioStatus().isEmpty())
        emit statusMessage(mPlayback->audioStatus());
    return true;
}

void VisemesEditor::updateActions()
{
    const visemes::VisemeModel *m = mDocument ? mDocument->visemes().model() : nullptr;
    const bool idle = mDocument && !mDocument->isBusy();
    const bool editable = idle && m;
    const QList<int> &sel = mGrid->selection();
    mMerge->setEnabled(editable && sel.size() == 2);
    mSplit->setEnabled(editable && sel.size() == 1 && m->viseme(sel[0]).members.size() >= 2);
    mName->setEnabled(editable && mShown >= 0);
    mRename->setEnabled(editable && mShown >= 0);
    const bool member = mMembers->currentRow() >= 0;
    mMoveButton->setEnabled(editable && member && mMoveTarget->count() > 0);
    mMoveTarget->setEnabled(editable && member && mMoveTarget->count() > 0);
    mPlay->setEnabled(m && member);
    mKnee->setEnabled(editable);
    mCluster->setEnabled(editable);
    mK->setEnabled(editable);
    mDiscover->setEnabled(idle);
    mVersions->setEnabled(idle && mVersions->count() > 0);
}

bool VisemesEditor::chooseK(int k)
{
    if (!mDocument || mDocument->refuseWhileBusy())
        return false;
    VisemesFacet &facet = mDocument->visemes();
    const StoredVisemeVersion *cur = facet.current();
    const std::int64_t before = cur ? cur->id : 0;
    const std::int64_t run = cur ? cur->gestureRun : 0;
    // The method of the sweep the k was read from, else of the model in use.
    const StoredSweep *sweep = facet.sweep();
    const std::string method = sweep ? sweep->method : cur ? cur->method : std::string();
    const visemes::ClusterMethod how
        = method == "kmeans++" ? visemes::ClusterMethod::KMeans : visemes::ClusterMethod::Graph;
    std::int64_t made = 0;
    QString error;
    const TaskResult r = mDocument->runJob(
        mStack, tr("Clustering the gestures into %n visemes...", nullptr, k),
        [&](const ProgressCallback &progress) { made = facet.cluster(k, how, run, progress); }, &error);
    if (r == TaskResult::Failed) {
        showMessage(error, true);
        return false;
    }
    if (r == TaskResult::Cancelled) {
        showMessage(tr("Clustering was cancelled; nothing was stored."), false);
        return false;
    }
    mDocument->undoStack()->push(new ClusterVisemes(mDocument, before, made, k));
    showMessage(tr("Clustered into %n visemes: model version %1, now the current one.", nullptr, k).arg(made), false);
    return true;
}

bool VisemesEditor::discover()
{
    if (!mDocument || mDocument->refuseWhileBusy())
        return false;
    pipeline::DiscoverProjectOptions o;
    o.sweep.first = mSweepFirst->value();
    o.sweep.last = mSweepLast->value();
    o.sweep.step = mSweepStep->value();
    o.sweep.method = visemes::ClusterMethod(mMethod->currentData().toInt());
    // The default range is made for the paper's corpus and is fitted to the gestures with
    // at least 4 per viseme; a range the user typed is kept up to the gesture count.
    const visemes::SweepOptions defaults;
    if (o.sweep.first != defaults.first || o.sweep.last != defaults.last || o.sweep.step != defaults.step)
        o.minPerViseme = 1;
    std::string why;
    if (!o.sweep.isValid(&why)) {
        showMessage(toQString(why), true);
        return false;
    }
    VisemesFacet &facet = mDocument->visemes();
    const StoredVisemeVersion *cur = facet.current();
    const std::int64_t before = cur ? cur->id : 0;
    pipeline::DiscoverProjectSummary summary;
    QString error;
    const TaskResult r = mDocument->runJob(
        mStack, tr("Discovering the visemes..."),
        [&](const ProgressCallback &progress) { summary = facet.discover(o, progress); }, &error);
    // The steps before a failure or a cancel have stored their results: a new gesture run
    // (the labelling editor's gesture tier shows it) and perhaps visemes.
    mDocument->gestures().runsChanged();
    facet.jobFinished();
    if (r == TaskResult::Failed) {
        showMessage(error, true);
        return false;
    }
    if (r == TaskResult::Cancelled) {
        showMessage(tr("Discovery was cancelled; the steps it finished are kept, the rest was not stored."), false);
        return false;
    }
    mDocument->undoStack()->push(
        new ChooseVisemeVersion(mDocument, before, summary.cluster.visemeVersion, tr("Discover Visemes")));
    showMessage(tr("Discovered %1 gestures and clustered them into %n visemes at the knee.", nullptr, summary.cluster.k)
                    .arg(summary.segment.gestures),
                false);
    return true;
}

bool VisemesEditor::mergeSelected()
{
    const visemes::VisemeModel *m = mDocument ? mDocument->visemes().model() : nullptr;
    const QList<int> sel = mGrid->selection();
    if (!m || sel.size() != 2 || mDocument->refuseWhileBusy())
        return false;
    const int keep = std::min(sel[0], sel[1]), gone = std::max(sel[0], sel[1]);
    try {
        const visemes::VisemeModel after = visemes::mergeVisemes(*m, mDocument->visemes().features(), keep, gone);
        const std::int64_t version = mDocument->visemes().current()->id;
        mDocument->undoStack()->push(new MergeVisemes(mDocument, version, m->assignment(), after.assignment(),
                                                      visemeTitle(keep), visemeTitle(gone)));
    } catch (const Error &e) {
        showMessage(toQString(e.what()), true);
        return false;
    }
    mGrid->setSelection({keep});
    showViseme(keep);
    return true;
}

bool VisemesEditor::splitSelected()
{
    const visemes::VisemeModel *m = mDocument ? mDocument->visemes().model() : nullptr;
    const QList<int> sel = mGrid->selection();
    if (!m || sel.size() != 1 || mDocument->refuseWhileBusy())
        return false;
    const int v = sel[0];
    const int added = m->visemeCount();
    try {
        const visemes::VisemeModel after = visemes::splitViseme(*m, mDocument->visemes().features(), v);
        const std::int64_t version = mDocument->visemes().current()->id;
        mDocument->undoStack()->push(
            new SplitViseme(mDocument, version, m->assignment(), after.assignment(), visemeTitle(v)));
    } catch (const Error &e) {
        showMessage(toQString(e.what()), true);
        return false;
    }
    // Both parts selected, so the next step can compare (or merge them back).
    mGrid->setSelection({added, v});
    showViseme(v);
    return true;
}

bool VisemesEditor::moveSelectedMember(int to)
{
    const visemes::VisemeModel *m = mDocument ? mDocument->visemes().model() : nullptr;
    const int row = mMembers->currentRow();
    if (!m || row < 0 || to < 0 || mDocument->refuseWhileBusy())
        return false;
    const std::size_t g = std::size_t(mMembers->item(row, 0)->data(Qt::UserRole).toInt());
    try {
        const visemes::VisemeModel after = visemes::moveGesture(*m, mDocument->visemes().features(), g, to);
        const std::int64_t version = mDocument->visemes().current()->id;
        mDocument->undoStack()->push(
            new MoveGestureToViseme(mDocument, version, m->assignment(), after.assignment(), visemeTitle(to)));
    } catch (const Error &e) {
        showMessage(toQString(e.what()), true);
        return false;
    }
    return true;
}

bool VisemesEditor::renameShown(const QString &name)
{
    const visemes::VisemeModel *m = mDocument ? mDocument->visemes().model() : nullptr;
    if (!m || mShown < 0 || mDocument->refuseWhileBusy())
        return false;
    try {
        const visemes::VisemeModel after = visemes::renameViseme(*m, mShown, name.toStdString());
        if (after.name(mShown) == m->name(mShown))
            return false;
        const std::int64_t version = mDocument->visemes().current()->id;
        mDocument->undoStack()->push(
            new RenameViseme(mDocument, version, m->assignment(), after.assignment(), visemeTitle(mShown)));
    } catch (const Error &e) {
        showMessage(toQString(e.what()), true);
        return false;
    }
    return true;
}

} // namespace dv
