// Fuzz harness: track CSVs (dv::aam::parseTrackCsv). What parses is written back and must
// read back to the same rows.

#include "dv/aam/trackfile.h"
#include "fuzzutil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace dv::aam;
    dvfuzz::refusalIsFine([&] {
        const auto rows = parseTrackCsv(dvfuzz::bytesOf(data, size), "fuzz.csv");
        if (rows.empty())
            return;
        // Write them again (same columns for every row, as the reader guarantees) and compare.
        std::string csv = trackCsvHeader(int(rows[0].points.size()), int(rows[0].c.size()));
        for (const TrackCsvRow &r : rows) {
            dv::StoredTrackFrame f;
            f.frame = r.frame;
            f.points = r.points;
            f.params = r.c;
            f.residual = r.residual;
            f.flagged = r.flagged;
            f.reinitialised = r.reinitialised;
            f.annotated = r.annotated;
            appendTrackCsvRows(csv, r.utterance, dv::TimeBase(25, 1), {f});
        }
        const auto again = parseTrackCsv(csv, "again.csv");
        dvfuzz::require(again.size() == rows.size(), "a track CSV written again reads back to as many rows");
        for (std::size_t i = 0; i < rows.size(); ++i)
            dvfuzz::require(again[i].utterance == rows[i].utterance && again[i].frame == rows[i].frame
                                && again[i].c.size() == rows[i].c.size()
                                && again[i].points.size() == rows[i].points.size(),
                            "a track CSV written again reads back to the same rows");
    });
    return 0;
}
