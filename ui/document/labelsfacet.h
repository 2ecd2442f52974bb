#pragma once
// The labels facet of a ProjectDocument: the utterances, each one's tiers (loaded on first
// use), the current utterance and the labelling selection.

#include "document/labelselection.h"
#include "dv/core/utterance.h"

#include <QObject>

#include <cstdint>
#include <map>
#include <vector>

namespace dv {

class ProjectDocument;

class LabelsFacet : public QObject
{
    Q_OBJECT

public:
    explicit LabelsFacet(ProjectDocument &document);

    const std::vector<UtteranceSummary> &utterances() const { return mSummaries; }
    // Loads (once) and returns the utterance; null if there is no such id.
    const Utterance *utterance(std::int64_t id);
    // Re-reads the list from the project (ProjectDocument::reload calls it).
    void reload();

    std::int64_t currentUtterance() const { return mCurrent; }
    void setCurrentUtterance(std::int64_t id);

    // Stores `tier` as tier `index` of utterance `id` (called by undo commands). On failure
    // reports the error, changes nothing, emits tierChanged (the views go back to what is
    // stored) and returns false.
    bool setTier(std::int64_t id, int index, const Tier &tier);

    const LabelSelection &selection() const { return mSelection; }
    void setSelection(const LabelSelection &selection);

signals:
    void utterancesChanged();
    void currentUtteranceChanged(std::int64_t id);
    void tierChanged(std::int64_t id, int tierIndex);
    void selectionChanged();

private:
    LabelSelection defaultSelection(std::int64_t id);

    ProjectDocument &mDocument;
    std::vector<UtteranceSummary> mSummaries;
    std::map<std::int64_t, Utterance> mLoaded;
    std::int64_t mCurrent = 0;
    LabelSelection mSelection;
};

} // namespace dv
