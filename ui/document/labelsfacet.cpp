#include "labelsfacet.h"

#include "document/projectdocument.h"
#include "dv/core/error.h"
#include "dv/core/phoneset.h"
#include "dv/plugin/qtconvert.h"
#include "dv/store/corpusstore.h"

namespace dv {

LabelsFacet::LabelsFacet(ProjectDocument &document)
    : mDocument(document)
{
}

const Utterance *LabelsFacet::utterance(std::int64_t id)
{
    auto it = mLoaded.find(id);
    if (it != mLoaded.end())
        return &it->second;
    try {
        auto [pos, inserted] = mLoaded.emplace(id, CorpusStore(mDocument.project()).loadUtterance(id));
        return &pos->second;
    } catch (const Error &e) {
        mDocument.reportError(toQString(e.what()));
        return nullptr;
    }
}

void LabelsFacet::reload()
{
    try {
        mSummaries = CorpusStore(mDocument.project()).utterances();
    } catch (const Error &e) {
        mDocument.reportError(toQString(e.what()));
    }
    mLoaded.clear();
    bool currentExists = false;
    for (const UtteranceSummary &s : mSummaries)
        currentExists |= s.id == mCurrent;
    if (!currentExists)
        mCurrent = mSummaries.empty() ? 0 : mSummaries.front().id;
    mSelection = defaultSelection(mCurrent);
    emit utterancesChanged();
    emit currentUtteranceChanged(mCurrent);
    emit selectionChanged();
}

LabelSelection LabelsFacet::defaultSelection(std::int64_t id)
{
    LabelSelection sel;
    if (const Utterance *u = id ? utterance(id) : nullptr) {
        if (u->tiers.phonesTier() >= 0)
            sel.tier = u->tiers.phonesTier();
        else if (!u->tiers.tiers.empty())
            sel.tier = 0;
    }
    return sel;
}

void LabelsFacet::setCurrentUtterance(std::int64_t id)
{
    if (id == mCurrent)
        return;
    mCurrent = id;
    mSelection = defaultSelection(id);
    emit currentUtteranceChanged(id);
    emit selectionChanged();
}

bool LabelsFacet::setTier(std::int64_t id, int index, const Tier &tier)
{
    if (mDocument.refuseWhileBusy()) {
        emit tierChanged(id, index);
        return false;
    }
    Utterance *u = nullptr;
    if (const Utterance *loaded = utterance(id))
        u = &mLoaded.at(loaded->id);
    if (!u || index < 0 || index >= int(u->tiers.tiers.size()))
        return false;
    try {
        CorpusStore(mDocument.project()).setTier(id, index, tier);
    } catch (const Error &e) {
        mDocument.reportError(toQString(e.what()));
        emit tierChanged(id, index);
        return false;
    }
    u->tiers.tiers[std::size_t(index)] = tier;
    // Keep the corpus table's counts current.
    for (UtteranceSummary &s : mSummaries) {
        if (s.id != id)
            continue;
        auto count = [&](int t) {
            int n = 0;
            if (t < 0)
                return 0;
            for (const Interval &iv : u->tiers.tiers[std::size_t(t)].intervals)
                n += !iv.label.empty() && !PhoneSet::timit().isSilence(iv.label);
            return n;
        };
        s.phoneCount = count(u->tiers.phonesTier());
        s.wordCount = count(u->tiers.wordsTier());
    }
    // A selection pointing past the edited tier's end would dangle.
    if (mSelection.tier == index) {
        if (mSelection.interval >= tier.size())
            mSelection.interval = tier.size() - 1;
        if (mSelection.boundary > tier.boundaryCount())
            mSelection.boundary = 0;
    }
    emit tierChanged(id, index);
    return true;
}

void LabelsFacet::setSelection(const LabelSelection &selection)
{
    if (selection == mSelection)
        return;
    mSelection = selection;
    emit selectionChanged();
}

} // namespace dv
