#include "utterancetablemodel.h"

#include "document/labelsfacet.h"
#include "document/landmarksfacet.h"
#include "document/modelsfacet.h"
#include "document/projectdocument.h"
#include "dv/plugin/qtconvert.h"

#include <QColor>
#include <QFileInfo>

namespace dv {

UtteranceTableModel::UtteranceTableModel(ProjectDocument *document, QObject *parent)
    : QAbstractTableModel(parent)
    , mDocument(document)
{
    connect(&document->labels(), &LabelsFacet::utterancesChanged, this, [this] {
        beginResetModel();
        endResetModel();
    });
    connect(&document->labels(), &LabelsFacet::tierChanged, this, [this](std::int64_t id, int) { onTierChanged(id); });
    connect(&document->landmarks(), &LandmarksFacet::landmarksChanged, this, [this](std::int64_t id, std::int64_t) { onTierChanged(id); });
    connect(&document->models(), &ModelsFacet::tracksChanged, this, [this] {
        if (rowCount() > 0)
            emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    });
}

int UtteranceTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(mDocument->labels().utterances().size());
}

int UtteranceTableModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

std::int64_t UtteranceTableModel::idAt(int row) const
{
    const auto &list = mDocument->labels().utterances();
    return row >= 0 && row < int(list.size()) ? list[std::size_t(row)].id : 0;
}

int UtteranceTableModel::rowOf(std::int64_t id) const
{
    const auto &list = mDocument->labels().utterances();
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (list[i].id == id)
            return int(i);
    }
    return -1;
}

QVariant UtteranceTableModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= int(mDocument->labels().utterances().size()))
        return {};
    const UtteranceSummary &u = mDocument->labels().utterances()[std::size_t(index.row())];
    const pipeline::UtteranceProgress p = mDocument->progress(u.id);
    if (role == IdRole)
        return QVariant::fromValue(qint64(u.id));
    if (role == Qt::ForegroundRole && index.column() == Tracked && p.flaggedFrames > 0)
        return QColor(190, 40, 30);
    if (role == Qt::TextAlignmentRole && index.column() != Name && index.column() != Status)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole && index.column() == Name) {
        QStringList lines;
        lines << toQString(u.name);
        if (!u.videoPath.empty())
            lines << tr("Video: %1").arg(toQString(u.videoPath));
        if (!u.audioPath.empty())
            lines << tr("Audio: %1").arg(toQString(u.audioPath));
        if (u.synthetic)
            lines << tr("Synthetic: made by the sample-corpus generator");
        return lines.join(QLatin1Char('\n'));
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case Name:
        return toQString(u.name);
    case Duration:
        return tr("%1 s").arg(u.duration, 0, 'f', 2);
    case Frames:
        return u.videoPath.empty() ? tr("no video") : QString::number(u.frameCount);
    case FrameRate:
        return u.videoPath.empty() ? QString() : toQString(u.fps.describe());
    case Words:
        return u.wordCount;
    case Phones:
        return u.phoneCount;
    case Annotated:
        return p.annotatedFrames;
    case Tracked:
        if (p.trackedFrames == 0)
            return QString();
        return p.flaggedFrames ? tr("%1 (%2 flagged)").arg(p.trackedFrames).arg(p.flaggedFrames) : QString::number(p.trackedFrames);
    case Status:
        if (u.tierCount == 0)
            return tr("no labels");
        if (u.phoneCount == 0)
            return tr("no phones tier");
        if (p.trackedFrames > 0 && p.trackedFrames >= u.frameCount)
            return p.flaggedFrames ? tr("tracked, %n frame(s) to check", nullptr, p.flaggedFrames) : tr("tracked");
        if (p.annotatedFrames > 0)
            return tr("annotated");
        return u.synthetic ? tr("labelled (synthetic)") : tr("labelled");
    }
    return {};
}

QVariant UtteranceTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Name:
        return tr("Utterance");
    case Duration:
        return tr("Duration");
    case Frames:
        return tr("Frames");
    case FrameRate:
        return tr("Frame rate");
    case Words:
        return tr("Words");
    case Phones:
        return tr("Phones");
    case Annotated:
        return tr("Annotated");
    case Tracked:
        return tr("Tracked");
    case Status:
        return tr("Annotation");
    }
    return {};
}

void UtteranceTableModel::onTierChanged(std::int64_t id)
{
    const int row = rowOf(id);
    if (row >= 0)
        emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
}

} // namespace dv
