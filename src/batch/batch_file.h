#pragma once
// A batch file: the scenarios to run (a scene file each, optionally a name, seed and render
// overrides) and render settings shared by all. scenes/paper.yaml lists the paper's four.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenario/render_scenario.h"

namespace mocapnav::batch {

struct ScenarioSpec {
    std::string name;  // output folder name; the scene's name by default
    std::filesystem::path scene_file;
    std::optional<long> seed;        // the scene's when absent
    scenario::RenderOptions render;  // the batch's render settings with this entry's overrides
    std::filesystem::path skeleton;  // motion.bvh retargeted onto it (the batch's unless given)
};

struct BatchSpec {
    std::string name, description;
    std::filesystem::path file;
    std::vector<ScenarioSpec> scenarios;
};

// Reads a batch file; scene paths are relative to it. Unknown keys, duplicate names and
// missing scene files are InputErrors naming the file, line and key.
BatchSpec LoadBatch(const std::filesystem::path& path);

// The scenarios of shard `index` (1-based) of `count`: every count-th one, so the shards are
// disjoint, together cover the batch, and stay balanced when scenes differ in cost. Pointers
// into `all`, which must outlive them: a shard copies no scenario.
std::vector<const ScenarioSpec*> Shard(const std::vector<ScenarioSpec>& all, int index, int count);
// Parses "I/N" with 1 <= I <= N; throws InputError.
void ParseShard(const std::string& text, int& index, int& count);

}  // namespace mocapnav::batch
