#include "samplecorpusdialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace dv {

SampleCorpusDialog::SampleCorpusDialog(QWidget *parent)
    : QDialog(parent)
    , mPath(new QLineEdit(this))
    , mSentences(new QSpinBox(this))
    , mSeed(new QSpinBox(this))
    , mSize(new QComboBox(this))
{
    setWindowTitle(tr("New Project from Sample Corpus"));
    auto *intro = new QLabel(tr("The sample corpus is <b>synthetic</b>: a rendered talking mouth speaking Harvard "
                                "sentences with Festival's voice, with the true landmarks and articulation of every "
                                "frame. It is for trying the studio and testing the pipeline; no person was recorded."),
                             this);
    intro->setWordWrap(true);
    mPath->setText(QDir::home().filePath(QStringLiteral("sample.dvproj")));
    auto *browse = new QPushButton(tr("Browse..."), this);
    connect(browse, &QPushButton::clicked, this, &SampleCorpusDialog::browse);
    auto *pathRow = new QHBoxLayout;
    pathRow->addWidget(mPath, 1);
    pathRow->addWidget(browse);
    mSentences->setRange(1, 2542);
    mSentences->setValue(20);
    mSentences->setToolTip(tr("About 3 seconds of speech each; 100 sentences take well under a minute to make"));
    mSeed->setRange(0, 999999);
    mSeed->setValue(1);
    mSeed->setToolTip(tr("The same seed makes the same corpus"));
    mSize->addItem(tr("320 × 240"), QSize(320, 240));
    mSize->addItem(tr("640 × 480"), QSize(640, 480));
    auto *form = new QFormLayout;
    form->addRow(tr("&Project file:"), pathRow);
    form->addRow(tr("&Sentences:"), mSentences);
    form->addRow(tr("S&eed:"), mSeed);
    form->addRow(tr("&Frame size:"), mSize);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    buttons->addButton(tr("&Create"), QDialogButtonBox::AcceptRole);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addLayout(form);
    layout->addWidget(buttons);
    resize(560, sizeHint().height());
}

void SampleCorpusDialog::browse()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Sample Project"), mPath->text(),
                                                tr("DV Studio projects (*.dvproj)"), nullptr,
                                                QFileDialog::DontConfirmOverwrite);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".dvproj");
    mPath->setText(path);
}

QString SampleCorpusDialog::projectPath() const
{
    return mPath->text().trimmed();
}

void SampleCorpusDialog::setProjectPath(const QString &path)
{
    mPath->setText(path);
}

int SampleCorpusDialog::sentences() const
{
    return mSentences->value();
}

void SampleCorpusDialog::setSentences(int n)
{
    mSentences->setValue(n);
}

quint64 SampleCorpusDialog::seed() const
{
    return quint64(mSeed->value());
}

QSize SampleCorpusDialog::frameSize() const
{
    return mSize->currentData().toSize();
}

} // namespace dv
