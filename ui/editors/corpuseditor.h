#pragma once
// The corpus editor: the utterance table of the project, and importing into it.

#include "editor.h"

#include <memory>

class QAction;
class QLabel;
class QSortFilterProxyModel;
class QTableView;
class QToolBar;

namespace dv {

class LabelIO;
class UtteranceTableModel;

class CorpusEditor : public Editor
{
    Q_OBJECT

public:
    explicit CorpusEditor(const LabelIO *labelIO, QObject *parent = nullptr);
    ~CorpusEditor() override;

    QString id() const override { return QStringLiteral("corpus"); }
    QString name() const override;
    QWidget *widget() const override;
    QList<QToolBar *> toolBars() const override;
    void setDocument(ProjectDocument *document) override;

    QTableView *table() const { return mTable; }
    QAction *importAction() const { return mImport; }
    QList<QAction *> fileActions() const override { return {mImport}; }

    // Opens the import dialog (also from the main window's File menu).
    void importFiles();

private:
    void openSelected();
    void updateSummary();

    const LabelIO *mLabelIO;
    ProjectDocument *mDocument = nullptr;
    QWidget *mWidget;
    QTableView *mTable;
    QLabel *mSummary;
    QToolBar *mToolBar;
    QAction *mImport;
    QAction *mOpen;
    std::unique_ptr<UtteranceTableModel> mModel;
    QSortFilterProxyModel *mProxy;
};

} // namespace dv
