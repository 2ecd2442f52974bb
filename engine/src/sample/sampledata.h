#pragma once
// Text files built into the engine (generated from tests/data/sample/ at build time).

namespace dv::sample {

extern const char kSentencesText[];
extern const char kFestivalPhonesText[];

} // namespace dv::sample
