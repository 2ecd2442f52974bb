// Fuzz harness: .pts landmark files (dv::aam::parsePts). What parses is written back, and
// an iBUG-68 shape is mapped to the lips-and-jaw scheme as readPtsForScheme would.

#include "dv/aam/landmarkscheme.h"
#include "dv/aam/pts.h"
#include "fuzzutil.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace dv::aam;
    dvfuzz::refusalIsFine([&] {
        const dv::Shape2d shape = parsePts(dvfuzz::bytesOf(data, size), "fuzz.pts");
        (void)formatPts(shape);
        if (shape.size() == 68)
            (void)fromIbug68(shape, dv::LandmarkScheme::lipsAndJaw34());
    });
    return 0;
}
