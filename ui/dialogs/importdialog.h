#pragma once
// The import dialog: pick a folder (files matched by base name) or the files of one
// utterance, see what will be imported, and import it in the background with progress
// and cancel.

#include "dv/store/importer.h"

#include <QDialog>

class QCheckBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace dv {

class LabelIO;
class ProjectDocument;

class ImportDialog : public QDialog
{
    Q_OBJECT

public:
    ImportDialog(ProjectDocument *document, const LabelIO *labelIO, QWidget *parent = nullptr);

    // Fills the plan from a folder or files (also used by tests and drag and drop).
    void setFolder(const QString &folder);
    void setFiles(const QStringList &files);

    const std::vector<ImportSource> &sources() const { return mSources; }
    // "Imported 3 utterances ..." after a successful import.
    QString resultSummary() const { return mResult; }

    // Runs the import (the Import button); returns false if nothing was imported.
    bool runImport();

private:
    void chooseFolder();
    void chooseFiles();
    void showPlan(const QStringList &warnings);

    ProjectDocument *mDocument;
    const LabelIO *mLabelIO;
    std::vector<ImportSource> mSources;
    QTableWidget *mTable;
    QLabel *mNotes;
    QCheckBox *mReplace;
    QCheckBox *mRequireLabels;
    QPushButton *mImportButton;
    QString mResult;
};

} // namespace dv
