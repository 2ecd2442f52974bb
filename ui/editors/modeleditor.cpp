#include "modeleditor.h"

#include "dialogs/backgroundtask.h"
#include "document/labelsfacet.h"
#include "document/landmarksfacet.h"
#include "document/modelsfacet.h"
#include "document/projectdocument.h"
#include "dv/plugin/qtconvert.h"
#include "widgets/modelview.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace dv {

ModelEditor::ModelEditor(QObject *parent)
    : Editor(parent)
    , mSplitter(new QSplitter(Qt::Horizontal))
    , mShapeVariance(new QDoubleSpinBox)
    , mAppearanceVariance(new QDoubleSpinBox)
    , mCombined(new QSpinBox)
    , mReference(new QSpinBox)
    , mLevels(new QSpinBox)
    , mJawRim(new QDoubleSpinBox)
    , mBuild(new QPushButton(tr("&Build Model")))
    , mStatus(new QLabel)
    , mModes(new QTableWidget(0, 4))
    , mView(new ModelView)
    , mSliderBox(new QWidget)
    , mReset(new QPushButton(tr("&Reset to Mean")))
{
    const aam::AamBuildOptions defaults;
    for (QDoubleSpinBox *b : {mShapeVariance, mAppearanceVariance}) {
        b->setRange(50, 100);
        b->setDecimals(1);
        b->setSuffix(QStringLiteral(" %"));
    }
    mShapeVariance->setValue(defaults.shapeVariance * 100);
    mShapeVariance->setToolTip(tr("The shape modes keep this much of the shape variance (the paper: 95%)"));
    mAppearanceVariance->setValue(defaults.appearanceVariance * 100);
    mAppearanceVariance->setToolTip(tr("Each appearance segment keeps this much of its variance (the paper: 95%)"));
    mCombined->setRange(1, 200);
    mCombined->setValue(defaults.combinedModes);
    mCombined->setToolTip(tr("Dimension of c, the combined parameters of each frame (the paper: 20)"));
    mReference->setRange(24, 1000);
    mReference->setValue(defaults.referenceWidth);
    mReference->setSuffix(tr(" px"));
    mReference->setToolTip(tr("Width in pixels of the mean-shape mesh the appearance is sampled on"));
    mLevels->setRange(1, 4);
    mLevels->setValue(defaults.levels);
    mLevels->setToolTip(tr("Resolution levels for fitting: more levels find the face from further away"));
    // AamBuildOptions::jawRim in percent; the lowest value is "automatic" (-1).
    mJawRim->setRange(-5, 50);
    mJawRim->setDecimals(0);
    mJawRim->setSingleStep(5);
    mJawRim->setSuffix(QStringLiteral(" %"));
    mJawRim->setSpecialValueText(tr("Automatic"));
    mJawRim->setValue(defaults.jawRim < 0 ? -5 : defaults.jawRim * 100);
    mJawRim->setToolTip(tr("A band outside the jaw line that the appearance covers too, as a share of each jaw "
                           "point's distance from the mouth. Automatic: 35% from video frames only, none when "
                           "photos are among the training images"));
    connect(mBuild, &QPushButton::clicked, this, [this] { buildModel(); });

    auto *settings = new QGroupBox(tr("Build settings"));
    auto *form = new QFormLayout(settings);
    form->addRow(tr("Shape variance:"), mShapeVariance);
    form->addRow(tr("Appearance variance:"), mAppearanceVariance);
    form->addRow(tr("Combined modes (c):"), mCombined);
    form->addRow(tr("Reference width:"), mReference);
    form->addRow(tr("Pyramid levels:"), mLevels);
    form->addRow(tr("Jaw rim:"), mJawRim);
    form->addRow(mBuild);
    mStatus->setWordWrap(true);
    mStatus->setTextInteractionFlags(Qt::TextSelectableByMouse);
    mModes->setHorizontalHeaderLabels({tr("Model"), tr("Mode"), tr("Variance"), tr("Cumulative")});
    mModes->verticalHeader()->hide();
    mModes->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mModes->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mModes->horizontalHeader()->setStretchLastSection(true);
    mModes->setAlternatingRowColors(true);
    mModes->setSelectionBehavior(QAbstractItemView::SelectRows);
    mModes->setEditTriggers(QAbstractItemView::NoEditTriggers);
    auto *left = new QWidget;
    auto *leftLayout = new QVBoxLayout(left);
    leftLayout->addWidget(settings);
    leftLayout->addWidget(mStatus);
    leftLayout->addWidget(mModes, 1);

    auto *explorer = new QWidget;
    auto *explorerLayout = new QVBoxLayout(explorer);
    auto *title = new QLabel(tr("<b>Mode explorer</b>: the model instance for the modes' values, live"));
    explorerLayout->addWidget(title);
    explorerLayout->addWidget(mView, 1);
    auto *scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setWidget(mSliderBox);
    scroll->setMinimumHeight(200);
    explorerLayout->addWidget(scroll);
    explorerLayout->addWidget(mReset, 0, Qt::AlignRight);
    connect(mReset, &QPushButton::clicked, this, [this] {
        for (const ModeSlider &s : mSliders) {
            const QSignalBlocker b(s.slider);
            s.slider->setValue(0);
        }
        renderInstance();
    });
    mSplitter->addWidget(left);
    mSplitter->addWidget(explorer);
    mSplitter->setStretchFactor(0, 2);
    mSplitter->setStretchFactor(1, 3);
    keepWidgets({mSplitter});
    setDocument(nullptr);
}

ModelEditor::~ModelEditor() = default;

QString ModelEditor::name() const
{
    return tr("Model");
}

QWidget *ModelEditor::widget() const
{
    return mSplitter;
}

void ModelEditor::setDocument(ProjectDocument *document)
{
    for (const auto &c : std::as_const(mConnections))
        disconnect(c);
    mConnections.clear();
    mDocument = document;
    mBuild->setEnabled(document != nullptr);
    if (document) {
        mConnections << connect(&document->models(), &ModelsFacet::modelChanged, this, &ModelEditor::refresh);
        mConnections << connect(&document->landmarks(), &LandmarksFacet::landmarksChanged, this, &ModelEditor::refresh);
    }
    refresh();
}

QString ModelEditor::statusText() const
{
    return mStatus->text();
}

void ModelEditor::activate()
{
    refresh();
}

void ModelEditor::refresh()
{
    mModes->setRowCount(0);
    if (!mDocument) {
        mStatus->setText(tr("No project is open."));
        mView->setPlaceholder(tr("No project is open."));
        rebuildSliders();
        return;
    }
    int annotated = 0;
    for (const UtteranceSummary &u : mDocument->labels().utterances())
        annotated += mDocument->progress(u.id).annotatedFrames;
    const pipeline::ProjectModel *m = mDocument->models().model();
    QString status = tr("%n annotated frame(s) in the project.", nullptr, annotated);
    if (annotated < 3)
        status += QLatin1Char(' ') + tr("Annotate at least 3 frames in the landmarks editor to build a model.");
    mBuild->setEnabled(annotated >= 3);
    if (!mDocument->models().modelError().isEmpty())
        status += QStringLiteral("<br><span style=\"color:#b02818\"><b>") + tr("The stored model cannot be used.")
            + QStringLiteral("</b> ") + mDocument->models().modelError().toHtmlEscaped() + QStringLiteral("</span>");
    if (m) {
        status += QStringLiteral("<br><b>") + tr("Model %1").arg(m->id) + QStringLiteral("</b>: ") +
                  toQString(m->model.summary()).toHtmlEscaped();
        // One row per mode: its share of its model's variance.
        for (aam::ModeKind kind : {aam::ModeKind::Shape, aam::ModeKind::Inner, aam::ModeKind::Face, aam::ModeKind::Combined}) {
            const int n = aam::modeCount(m->model, kind);
            double total = 0;
            for (int i = 0; i < n; ++i)
                total += aam::modeVariance(m->model, kind, i);
            const double all = kind == aam::ModeKind::Shape   ? m->model.shapeTotalVariance()
                               : kind == aam::ModeKind::Inner ? m->model.innerTotalVariance()
                               : kind == aam::ModeKind::Face  ? m->model.faceTotalVariance()
                                                              : m->model.combinedTotalVariance();
            double cumulative = 0;
            const QString label = kind == aam::ModeKind::Shape   ? tr("shape")
                                  : kind == aam::ModeKind::Inner ? tr("inner mouth")
                                  : kind == aam::ModeKind::Face  ? tr("face")
                                                                 : tr("combined");
            for (int i = 0; i < n; ++i) {
                const double v = aam::modeVariance(m->model, kind, i);
                cumulative += v;
                const int row = mModes->rowCount();
                mModes->insertRow(row);
                mModes->setItem(row, 0, new QTableWidgetItem(label));
                mModes->setItem(row, 1, new QTableWidgetItem(QString::number(i + 1)));
                mModes->setItem(row, 2, new QTableWidgetItem(tr("%1 %").arg(100 * v / std::max(1e-12, all), 0, 'f', 1)));
                mModes->setItem(row, 3, new QTableWidgetItem(tr("%1 %").arg(100 * cumulative / std::max(1e-12, all), 0, 'f', 1)));
            }
        }
    }
    mStatus->setText(status);
    // The whole table in view across: the pane is as wide as its columns.
    mModes->resizeColumnsToContents();
    int width = 2 * mModes->frameWidth() + mModes->style()->pixelMetric(QStyle::PM_ScrollBarExtent) + 4;
    for (int c = 0; c < mModes->columnCount(); ++c)
        width += mModes->horizontalHeader()->sectionSize(c);
    mModes->setMinimumWidth(width);
    rebuildSliders();
}

void ModelEditor::rebuildSliders()
{
    for (const ModeSlider &s : mSliders) {
        delete s.slider;
        delete s.value;
    }
    mSliders.clear();
    delete mSliderBox->layout();
    qDeleteAll(mSliderBox->findChildren<QLabel *>(QString(), Qt::FindDirectChildrenOnly));
    const pipeline::ProjectModel *m = mDocument ? mDocument->models().model() : nullptr;
    mReset->setEnabled(m != nullptr);
    if (!m) {
        mSliderBox->setMinimumHeight(0);
        mView->setPlaceholder(!mDocument ? QString()
                              : mDocument->models().modelError().isEmpty() ? tr("No model yet: build one from the annotated frames.")
                                                                   : tr("The stored model cannot be used: build it again."));
        return;
    }
    auto *grid = new QGridLayout(mSliderBox);
    int row = 0;
    for (const auto &[kind, count] : {std::pair{aam::ModeKind::Shape, 3}, std::pair{aam::ModeKind::Inner, 3},
                                      std::pair{aam::ModeKind::Face, 3}, std::pair{aam::ModeKind::Combined, 5}}) {
        const QString label = kind == aam::ModeKind::Shape   ? tr("Shape %1")
                              : kind == aam::ModeKind::Inner ? tr("Inner mouth %1")
                              : kind == aam::ModeKind::Face  ? tr("Face %1")
                                                             : tr("Combined c%1");
        for (int i = 0; i < std::min(count, aam::modeCount(m->model, kind)); ++i) {
            auto *name = new QLabel(label.arg(i + 1), mSliderBox);
            auto *slider = new QSlider(Qt::Horizontal, mSliderBox);
            slider->setRange(-300, 300);
            slider->setSingleStep(10);
            slider->setPageStep(50);
            slider->setToolTip(tr("Standard deviations of this mode, from -3 to +3"));
            auto *value = new QLabel(tr("%1 sd").arg(0.0, 0, 'f', 1), mSliderBox);
            value->setMinimumWidth(60);
            grid->addWidget(name, row, 0);
            grid->addWidget(slider, row, 1);
            grid->addWidget(value, row, 2);
            // Shown now, not at the next event loop turn, so a grab right after sees them.
            for (QWidget *w : {static_cast<QWidget *>(name), static_cast<QWidget *>(slider), static_cast<QWidget *>(value)})
                w->show();
            ++row;
            mSliders.push_back({kind, i, slider, value});
            connect(slider, &QSlider::valueChanged, this, [this, value](int v) {
                value->setText(tr("%1 sd").arg(v / 100.0, 0, 'f', 1));
                renderInstance();
            });
        }
    }
    // Rows at their natural height: the scroll area scrolls rather than squeezing them.
    mSliderBox->setMinimumHeight(grid->sizeHint().height());
    renderInstance();
}

void ModelEditor::renderInstance()
{
    const pipeline::ProjectModel *m = mDocument ? mDocument->models().model() : nullptr;
    if (!m)
        return;
    // Shape and appearance sliders add to each other; combined modes add through eq 3.
    aam::ModelParams params;
    std::vector<double> c(std::size_t(m->model.combinedModes()), 0.0);
    bool anyCombined = false;
    for (const ModeSlider &s : mSliders) {
        const double v = s.slider->value() / 100.0 * std::sqrt(aam::modeVariance(m->model, s.kind, s.mode));
        std::vector<double> *target = s.kind == aam::ModeKind::Shape   ? &params.shape
                                      : s.kind == aam::ModeKind::Inner ? &params.inner
                                      : s.kind == aam::ModeKind::Face  ? &params.face
                                                                       : nullptr;
        if (!target) {
            c[std::size_t(s.mode)] = v;
            anyCombined |= v != 0;
            continue;
        }
        if (int(target->size()) <= s.mode)
            target->resize(std::size_t(s.mode + 1), 0.0);
        (*target)[std::size_t(s.mode)] += v;
    }
    if (anyCombined) {
        const aam::ModelParams fromC = m->model.split(c);
        auto add = [](std::vector<double> &a, const std::vector<double> &b) {
            if (a.size() < b.size())
                a.resize(b.size(), 0.0);
            for (std::size_t i = 0; i < b.size(); ++i)
                a[i] += b[i];
        };
        add(params.shape, fromC.shape);
        add(params.inner, fromC.inner);
        add(params.face, fromC.face);
    }
    const Image img = m->model.render(params, 480, 360);
    mView->setImage(QImage(img.pixels.data(), img.width, img.height, img.width * 3, QImage::Format_RGB888).copy());
}

bool ModelEditor::buildModel()
{
    if (!mDocument)
        return false;
    aam::AamBuildOptions o;
    o.shapeVariance = mShapeVariance->value() / 100.0;
    o.appearanceVariance = mAppearanceVariance->value() / 100.0;
    o.combinedModes = mCombined->value();
    o.referenceWidth = mReference->value();
    o.levels = mLevels->value();
    o.jawRim = mJawRim->value() < 0 ? -1.0 : mJawRim->value() / 100.0;
    QString error;
    ProjectDocument *doc = mDocument;
    const TaskResult r = mDocument->runJob(mSplitter, tr("Building the appearance model..."),
                                         [&](const ProgressCallback &progress) { doc->models().buildModel(o, progress); }, &error);
    mDocument->models().modelsChanged();
    if (r == TaskResult::Failed) {
        emit statusMessage(error);
        mStatus->setText(mStatus->text() + QStringLiteral("<br><font color=\"#b02020\">") + error.toHtmlEscaped() +
                         QStringLiteral("</font>"));
        return false;
    }
    if (r == TaskResult::Cancelled) {
        emit statusMessage(tr("Building the model was cancelled."));
        return false;
    }
    emit statusMessage(tr("Built the appearance model."));
    return true;
}

} // namespace dv
