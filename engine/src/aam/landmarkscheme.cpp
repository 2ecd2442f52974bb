#include "dv/aam/landmarkscheme.h"

namespace dv {

const LandmarkScheme &LandmarkScheme::lipsAndJaw34()
{
    static const LandmarkScheme scheme = [] {
        LandmarkScheme s;
        s.mName = "lips-and-jaw-34";
        LandmarkContour jaw{"jaw", {}, false};
        for (int i = 0; i < 14; ++i) {
            s.mPointNames.push_back("jaw " + std::to_string(i + 1));
            s.mIbug.push_back(1.0 + 14.0 * i / 13.0);
            jaw.points.push_back(i);
        }
        LandmarkContour outer{"outer lip", {}, true};
        const char *outerNames[12] = {"outer corner (image left)", "outer upper 1", "outer upper 2", "outer upper middle",
                                      "outer upper 4", "outer upper 5", "outer corner (image right)", "outer lower 5",
                                      "outer lower 4", "outer lower middle", "outer lower 2", "outer lower 1"};
        for (int i = 0; i < 12; ++i) {
            s.mPointNames.push_back(outerNames[i]);
            s.mIbug.push_back(48 + i);
            outer.points.push_back(14 + i);
        }
        LandmarkContour inner{"inner lip", {}, true};
        const char *innerNames[8] = {"inner corner (image left)", "inner upper 1", "inner upper middle", "inner upper 3",
                                     "inner corner (image right)", "inner lower 3", "inner lower middle", "inner lower 1"};
        for (int i = 0; i < 8; ++i) {
            s.mPointNames.push_back(innerNames[i]);
            s.mIbug.push_back(60 + i);
            inner.points.push_back(26 + i);
        }
        s.mContours = {jaw, outer, inner};
        return s;
    }();
    return scheme;
}

const LandmarkContour *LandmarkScheme::contour(const std::string &name) const
{
    for (const LandmarkContour &c : mContours) {
        if (c.name == name)
            return &c;
    }
    return nullptr;
}

} // namespace dv
