#include "scenario/character.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.h"
#include "mocap/clip_library.h"
#include "motiondb/clip_analysis.h"

namespace mocapnav::scenario {

Character LoadCharacter(const DataOptions& data, const std::string& clip) {
    const auto folders = data.Folders();
    const std::filesystem::path path = folders[0].second / (clip + ".bvh");
    if (!std::filesystem::exists(path)) {
        throw core::InputError({path.string()},
                               "the character's clip is not in the motion-capture folder");
    }
    const mocap::Clip c = mocap::LoadClipAnywhere(path, 0);
    const motiondb::ClipAnalysis a = motiondb::AnalyseClip(c, path.string());
    Character ch;
    ch.clip = clip;
    ch.stature_m = a.stats.stature_m;
    for (int p = 0; p < motiondb::kNumPoints; ++p) {
        std::vector<double> row(static_cast<size_t>(a.heights.cols()));
        for (Eigen::Index f = 0; f < a.heights.cols(); ++f)
            row[static_cast<size_t>(f)] = a.heights(p, f);
        std::nth_element(row.begin(), row.begin() + static_cast<long>(row.size() / 2), row.end());
        ch.neutral[static_cast<size_t>(p)] = row[row.size() / 2];
    }
    ch.box_model = planner::BoxModelParams::FromPointHeights(ch.neutral, ch.stature_m);
    ch.source = fmt::format(
        "{} (stature {:.2f} m, median walking point heights {:.2f}/{:.2f}/{:.2f}/{:.2f}/{:.2f} m)",
        path.string(), ch.stature_m, ch.neutral[0], ch.neutral[1], ch.neutral[2], ch.neutral[3],
        ch.neutral[4]);
    return ch;
}

Character CharacterFromStature(double stature_m) {
    Character ch;
    ch.clip = "";
    ch.stature_m = stature_m;
    ch.box_model = planner::BoxModelParams::FromStature(stature_m);
    ch.neutral = ch.box_model.Neutral();
    ch.source = fmt::format(
        "CMU proportions scaled to a stature of {:.2f} m (no motion-capture data used)", stature_m);
    return ch;
}

}  // namespace mocapnav::scenario
