#pragma once
// Which clips and labels enter the motion database, and how they are turned into examples.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "motiondb/height_vector.h"
#include "motiondb/motion_example.h"

namespace mocapnav::motiondb {

struct DatabaseConfig {
    std::vector<std::string> labels = {"walk", "run", "jump", "bend", "crawl"};
    // Clip names (file stems) to use; empty means every clip whose label is in `labels`.
    // The default mirrors the paper's 16 CMU clips of walking/running, jumping and bending.
    std::vector<std::string> clips = PaperClips();
    // Use every clip of the extra folder whose label is in `labels` (when it is loaded).
    bool all_extra_clips = true;
    HeightVectorParams vector;
    CuttingRule cutting;
    int components = 3;           // k; ignored when variance_share > 0
    double variance_share = 0.0;  // > 0: the smallest k holding this share (e.g. 0.9)
    int neighbours = 3;           // k of k-nearest neighbours
    // > 0: the behaviour is voted on in the first this many components, then walk against run
    // among the gait examples in all of them (beyond the paper: its third component took
    // held-out bends for runs). 0: one vote in all components, as the paper.
    int behaviour_components = 2;
    // A query farther than reject_factor x the median nearest-neighbour distance between
    // examples is "unknown".
    double reject_factor = 4.0;

    static std::vector<std::string> PaperClips();
    // Reads a YAML file; unknown keys are errors naming file, line and key path.
    static DatabaseConfig FromYaml(const std::filesystem::path& path);
    nlohmann::json ToJson() const;
    // Throws InputError naming `file` when a field is out of range.
    static DatabaseConfig FromJson(const nlohmann::json& j, const std::string& file = "");
    // The first field out of its range ("m 0: expected 2 to 100000"), or "" when all are in.
    std::string Problem() const;
    // Whether a clip of a collection enters the database.
    bool Selects(const std::string& collection, const std::string& clip,
                 const std::string& label) const;
};

}  // namespace mocapnav::motiondb
