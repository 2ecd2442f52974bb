#include "importdialog.h"

#include "document/projectdocument.h"
#include "dv/core/error.h"
#include "dv/plugin/labelio.h"
#include "dv/plugin/qtconvert.h"
#include "dv/store/importer.h"

#include <QApplication>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QVBoxLayout>


namespace dv {

ImportDialog::ImportDialog(ProjectDocument *document, const LabelIO *labelIO, QWidget *parent)
    : QDialog(parent)
    , mDocument(document)
    , mLabelIO(labelIO)
    , mTable(new QTableWidget(0, 4, this))
    , mNotes(new QLabel(this))
    , mReplace(new QCheckBox(tr("Replace utterances that are already in the project"), this))
    , mRequireLabels(new QCheckBox(tr("Skip videos that have no label file"), this))
{
    setWindowTitle(tr("Import into %1").arg(document->displayName()));
    resize(820, 480);
    auto *chooseFolder = new QPushButton(tr("Choose &Folder..."), this);
    auto *chooseFiles = new QPushButton(tr("Choose F&iles..."), this);
    connect(chooseFolder, &QPushButton::clicked, this, &ImportDialog::chooseFolder);
    connect(chooseFiles, &QPushButton::clicked, this, &ImportDialog::chooseFiles);
    auto *intro = new QLabel(tr("Choose a folder to import every utterance in it (clip.mp4, clip.wav and "
                                "clip.TextGrid make the utterance \"clip\"), or the files of one utterance: a "
                                "video, an optional WAV or FLAC file, and label files."),
                             this);
    intro->setWordWrap(true);
    mTable->setHorizontalHeaderLabels({tr("Utterance"), tr("Video"), tr("Audio"), tr("Labels")});
    mTable->horizontalHeader()->setStretchLastSection(true);
    mTable->verticalHeader()->hide();
    mTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mNotes->setWordWrap(true);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    mImportButton = buttons->addButton(tr("&Import"), QDialogButtonBox::AcceptRole);
    mImportButton->setEnabled(false);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(mImportButton, &QPushButton::clicked, this, [this] {
        if (runImport())
            accept();
    });

    auto *choose = new QHBoxLayout;
    choose->addWidget(chooseFolder);
    choose->addWidget(chooseFiles);
    choose->addStretch();
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addLayout(choose);
    layout->addWidget(mTable, 1);
    layout->addWidget(mNotes);
    layout->addWidget(mReplace);
    layout->addWidget(mRequireLabels);
    layout->addWidget(buttons);
}

void ImportDialog::chooseFolder()
{
    QSettings settings;
    const QString dir = QFileDialog::getExistingDirectory(
        this, tr("Import Folder"), settings.value(QStringLiteral("import/lastFolder")).toString());
    if (dir.isEmpty())
        return;
    settings.setValue(QStringLiteral("import/lastFolder"), dir);
    setFolder(dir);
}

void ImportDialog::chooseFiles()
{
    QSettings settings;
    const QString filter = tr("Videos, audio and labels (*.mp4 *.m4v *.mov *.avi *.mkv *.webm *.mpg *.mpeg *.wav "
                              "*.flac *.TextGrid *.phn *.wrd *.lab *.mlf *.segs *.align *.txt);;")
        + mLabelIO->fileDialogFilter(false) + tr(";;All files (*)");
    const QStringList files
        = QFileDialog::getOpenFileNames(this, tr("Import Files of One Utterance"),
                                        settings.value(QStringLiteral("import/lastFolder")).toString(), filter);
    if (files.isEmpty())
        return;
    settings.setValue(QStringLiteral("import/lastFolder"), QFileInfo(files.first()).absolutePath());
    setFiles(files);
}

void ImportDialog::setFolder(const QString &folder)
{
    try {
        ImportPlan plan = planFolderImport(toPath(folder), mLabelIO->externalFormats());
        mSources = std::move(plan.sources);
        QStringList warnings;
        for (const std::string &w : plan.warnings)
            warnings << toQString(w);
        showPlan(warnings);
    } catch (const Error &e) {
        mSources.clear();
        showPlan({toQString(e.what())});
    }
}

void ImportDialog::setFiles(const QStringList &files)
{
    try {
        std::vector<std::filesystem::path> paths;
        for (const QString &f : files)
            paths.push_back(toPath(f));
        mSources = {sourceFromFiles(paths, mLabelIO->externalFormats())};
        showPlan({});
    } catch (const Error &e) {
        mSources.clear();
        showPlan({toQString(e.what())});
    }
}

void ImportDialog::showPlan(const QStringList &warnings)
{
    mTable->setRowCount(int(mSources.size()));
    for (int row = 0; row < int(mSources.size()); ++row) {
        const ImportSource &s = mSources[std::size_t(row)];
        QStringList labels;
        for (const auto &l : s.labels)
            labels << toQString(l.filename());
        if (!s.extraTiers.empty())
            labels << tr("%n tier(s) from a master label file", nullptr, int(s.extraTiers.size()));
        if (!s.transcript.empty())
            labels << tr("transcript %1").arg(toQString(s.transcript.filename()));
        const QString audio = !s.audio.empty() ? toQString(s.audio.filename())
            : !s.video.empty()                 ? tr("(the video's own track)")
                                               : QString();
        const QStringList cells{toQString(s.name), toQString(s.video.filename()), audio,
                                labels.join(QStringLiteral(", "))};
        for (int c = 0; c < cells.size(); ++c)
            mTable->setItem(row, c, new QTableWidgetItem(cells[c]));
    }
    mTable->resizeColumnsToContents();
    QString notes = tr("%n utterance(s) to import.", nullptr, int(mSources.size()));
    if (!warnings.isEmpty())
        notes += QLatin1Char('\n') + warnings.join(QLatin1Char('\n'));
    mNotes->setText(notes);
    mImportButton->setEnabled(!mSources.empty());
}

bool ImportDialog::runImport()
{
    if (mSources.empty())
        return false;
    ImportOptions options;
    options.replaceExisting = mReplace->isChecked();
    options.requireLabels = mRequireLabels->isChecked();
    options.external = mLabelIO->externalFormats();

    // One job on the document (busy from the first moment: no edit interleaves with the
    // import's writes), with progress and Cancel; see ProjectDocument::runJob.
    ImportSummary summary;
    const auto sources = mSources;
    QString error;
    const TaskResult result = mDocument->runJob(
        this, tr("Importing..."),
        [&](const ProgressCallback &progress) { summary = mDocument->importSources(sources, options, progress); },
        &error);
    if (result == TaskResult::Failed) {
        summary.failed = std::max(summary.failed, 1);
        summary.messages.push_back(toStdString(error));
    }
    mDocument->reload();

    mResult = tr("Imported %n utterance(s)", nullptr, summary.imported);
    if (summary.replaced)
        mResult += tr(", replaced %n", nullptr, summary.replaced);
    if (summary.skipped)
        mResult += tr(", skipped %n already in the project", nullptr, summary.skipped);
    if (summary.failed)
        mResult += tr(", %n failed", nullptr, summary.failed);
    if (summary.cancelled)
        mResult += tr(" (cancelled)");
    if (!summary.messages.empty()) {
        QStringList lines;
        for (const std::string &m : summary.messages)
            lines << toQString(m);
        QMessageBox box(summary.failed ? QMessageBox::Warning : QMessageBox::Information, tr("Import"),
                        mResult + QLatin1Char('.'), QMessageBox::Ok, this);
        box.setDetailedText(lines.join(QLatin1Char('\n')));
        if (!qEnvironmentVariableIsSet("DV_NO_MODAL_DIALOGS"))
            box.exec();
    }
    return summary.imported + summary.replaced > 0;
}

} // namespace dv
