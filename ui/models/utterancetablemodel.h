#pragma once
// The corpus table: one row per utterance of the document. Read-only for now; the
// annotation-status columns grow with landmarks and tracking.

#include <QAbstractTableModel>

#include <cstdint>

namespace dv {

class ProjectDocument;

class UtteranceTableModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Name, Duration, Frames, FrameRate, Words, Phones, Annotated, Tracked, Status, ColumnCount };
    static constexpr int IdRole = Qt::UserRole + 1;

    explicit UtteranceTableModel(ProjectDocument *document, QObject *parent = nullptr);

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    std::int64_t idAt(int row) const;
    int rowOf(std::int64_t id) const;

private:
    void onTierChanged(std::int64_t id);

    ProjectDocument *mDocument;
};

} // namespace dv
