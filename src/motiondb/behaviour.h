#pragma once
// The behaviours the pipeline acts on, by name. Labels stay strings where they are read and
// written (manifests, the database file, metrics.json, the database's configurable label list);
// every decision on a label goes through Behaviour, so that the names live here alone.

#include <string_view>

namespace mocapnav::motiondb {

enum class Behaviour { kWalk, kRun, kJump, kBend, kCrawl, kOther };

// kOther for any label that is none of the five (a manifest's "other", the classifier's
// "unknown").
constexpr Behaviour BehaviourOf(std::string_view label) {
    if (label == "walk") return Behaviour::kWalk;
    if (label == "run") return Behaviour::kRun;
    if (label == "jump") return Behaviour::kJump;
    if (label == "bend") return Behaviour::kBend;
    if (label == "crawl") return Behaviour::kCrawl;
    return Behaviour::kOther;
}

// Walk and run: one behaviour, the gait, to the classifier's first stage and to the
// walk/run-as-one accuracy; told apart by speed.
constexpr bool IsGait(Behaviour b) { return b == Behaviour::kWalk || b == Behaviour::kRun; }
// Bend and crawl: the head box lowered.
constexpr bool IsLowering(Behaviour b) { return b == Behaviour::kBend || b == Behaviour::kCrawl; }
// Jump and bend: the events a database example's window is cut around its peak.
constexpr bool IsPeakedEvent(Behaviour b) { return b == Behaviour::kJump || b == Behaviour::kBend; }

}  // namespace mocapnav::motiondb
