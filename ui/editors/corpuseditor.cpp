#include "corpuseditor.h"

#include "dialogs/importdialog.h"
#include "document/labelsfacet.h"
#include "document/projectdocument.h"
#include "dv/store/project.h"
#include "models/utterancetablemodel.h"

#include <QAction>
#include <QHeaderView>
#include <QLabel>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

namespace dv {

CorpusEditor::CorpusEditor(const LabelIO *labelIO, QObject *parent)
    : Editor(parent)
    , mLabelIO(labelIO)
    , mWidget(new QWidget)
    , mTable(new QTableView(mWidget))
    , mSummary(new QLabel(mWidget))
    , mToolBar(new QToolBar(tr("Corpus")))
    , mProxy(new QSortFilterProxyModel(this))
{
    mToolBar->setObjectName(QStringLiteral("corpusToolBar"));
    mImport = mToolBar->addAction(QIcon::fromTheme(QStringLiteral("document-import")), tr("&Import..."));
    mImport->setToolTip(tr("Import videos, audio and label files into the project"));
    // One action in the toolbar and in File (fileActions()): a second action with the
    // same key would make Ctrl+I ambiguous, and Qt would ignore it.
    mImport->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    connect(mImport, &QAction::triggered, this, &CorpusEditor::importFiles);
    mOpen = mToolBar->addAction(QIcon::fromTheme(QStringLiteral("document-edit")), tr("&Label Utterance"));
    mOpen->setToolTip(tr("Open the selected utterance in the labelling editor"));
    connect(mOpen, &QAction::triggered, this, &CorpusEditor::openSelected);

    mTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    mTable->setSelectionMode(QAbstractItemView::SingleSelection);
    mTable->setSortingEnabled(true);
    mTable->setAlternatingRowColors(true);
    mTable->verticalHeader()->hide();
    mTable->horizontalHeader()->setStretchLastSection(true);
    mProxy->setSortRole(Qt::DisplayRole);
    mTable->setModel(mProxy);
    connect(mTable, &QTableView::doubleClicked, this, [this] { openSelected(); });

    mSummary->setMargin(6);
    mSummary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *layout = new QVBoxLayout(mWidget);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mSummary);
    layout->addWidget(mTable, 1);
    keepWidgets({mToolBar, mWidget});
    setDocument(nullptr);
}

CorpusEditor::~CorpusEditor() = default;

QString CorpusEditor::name() const
{
    return tr("Corpus");
}

QWidget *CorpusEditor::widget() const
{
    return mWidget;
}

QList<QToolBar *> CorpusEditor::toolBars() const
{
    return {mToolBar};
}

void CorpusEditor::setDocument(ProjectDocument *document)
{
    mDocument = document;
    mProxy->setSourceModel(nullptr);
    mModel.reset();
    mImport->setEnabled(document != nullptr);
    mOpen->setEnabled(document != nullptr);
    if (!document) {
        mSummary->setText(tr("No project is open. Use File > New or File > Open."));
        return;
    }
    mModel = std::make_unique<UtteranceTableModel>(document);
    mProxy->setSourceModel(mModel.get());
    mTable->resizeColumnsToContents();
    mTable->horizontalHeader()->resizeSection(UtteranceTableModel::Name,
                                              std::max(160, mTable->horizontalHeader()->sectionSize(0)));
    connect(&document->labels(), &LabelsFacet::utterancesChanged, this, &CorpusEditor::updateSummary);
    connect(&document->labels(), &LabelsFacet::tierChanged, this, &CorpusEditor::updateSummary);
    connect(&document->labels(), &LabelsFacet::currentUtteranceChanged, this, [this](std::int64_t id) {
        const int row = mModel ? mModel->rowOf(id) : -1;
        if (row >= 0)
            mTable->selectRow(mProxy->mapFromSource(mModel->index(row, 0)).row());
    });
    connect(mTable->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex &current) {
                if (mDocument && current.isValid())
                    mDocument->labels().setCurrentUtterance(mModel->idAt(mProxy->mapToSource(current).row()));
            });
    updateSummary();
    const int row = mModel->rowOf(document->labels().currentUtterance());
    if (row >= 0)
        mTable->selectRow(mProxy->mapFromSource(mModel->index(row, 0)).row());
}

void CorpusEditor::updateSummary()
{
    if (!mDocument)
        return;
    int phones = 0;
    double seconds = 0;
    int synthetic = 0;
    for (const UtteranceSummary &u : mDocument->labels().utterances()) {
        phones += u.phoneCount;
        seconds += u.duration;
        synthetic += u.synthetic;
    }
    const int n = int(mDocument->labels().utterances().size());
    QString text = tr("%n utterance(s), %1 s, %2 phones", nullptr, n).arg(seconds, 0, 'f', 1).arg(phones);
    if (synthetic > 0)
        text += QStringLiteral("  ·  ") + tr("%n synthetic (made by the sample-corpus generator)", nullptr, synthetic);
    if (n == 0)
        text = tr("The project is empty. Import videos and label files with Import (Ctrl+I).");
    mSummary->setText(text);
}

void CorpusEditor::openSelected()
{
    if (!mDocument)
        return;
    const QModelIndex current = mTable->currentIndex();
    if (current.isValid())
        mDocument->labels().setCurrentUtterance(mModel->idAt(mProxy->mapToSource(current).row()));
    if (mDocument->labels().currentUtterance())
        emit switchRequested(QStringLiteral("labelling"));
}

void CorpusEditor::importFiles()
{
    if (!mDocument)
        return;
    emit switchRequested(id());
    ImportDialog dialog(mDocument, mLabelIO, mWidget);
    if (dialog.exec() == QDialog::Accepted)
        emit statusMessage(dialog.resultSummary());
}

} // namespace dv
