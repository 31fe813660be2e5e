#pragma once
// `mocapnav compare --accept`: the candidate becomes the baseline. Only what compare reads is
// copied (frames and their standard-error images; a scenario's metrics.json, plan.json,
// path.csv, motion.json, motion.bvh, render.json, video.mp4), and a baseline keeps its shape:
// frames follow the candidate's, while a kind of file the baseline leaves out (a committed CI
// baseline without motion.bvh, say) is not added. A missing baseline is created whole.
// Every file is replaced atomically; what changes is listed before anything is written.

#include <filesystem>
#include <string>
#include <vector>

namespace mocapnav::compare {

struct AcceptChange {
    enum Kind { kAdd, kUpdate, kRemove } kind = kUpdate;
    std::filesystem::path relative;  // to the baseline (and the candidate)
};

// What accepting would change; unchanged files are left out. Throws InputError when the
// candidate is missing or not of a kind compare reads.
std::vector<AcceptChange> PlanAccept(const std::filesystem::path& baseline,
                                     const std::filesystem::path& candidate);

// Carries the plan out.
void ApplyAccept(const std::vector<AcceptChange>& changes, const std::filesystem::path& baseline,
                 const std::filesystem::path& candidate);

const char* AcceptKindName(AcceptChange::Kind kind);

}  // namespace mocapnav::compare
