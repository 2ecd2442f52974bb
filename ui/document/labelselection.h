#pragma once

namespace dv {

// What is selected in the labelling editor. Times in seconds.
struct LabelSelection
{
    int tier = -1; // selected tier index, -1 none
    int interval = -1; // selected interval in that tier, -1 none
    int boundary = 0; // selected boundary in that tier (1..n-1), 0 none
    int gesture = -1; // selected gesture of the gestures tier (then tier is -1), -1 none
    double cursor = 0; // the cursor time
    double start = 0; // selected time range; start == end: none
    double end = 0;

    friend bool operator==(const LabelSelection &, const LabelSelection &) = default;
};

} // namespace dv
