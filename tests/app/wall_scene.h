#pragma once
// The scene the compare tests render: a low wall across a small room (walk, jump, walk),
// whose obstacle can be moved or recoloured, and a JSON reader for what compare writes.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"

namespace mocapnav::testing {

// The scene file's text: the wall's centre ("[0, 0, 0.125]"), its colour ("" for the
// default) and an optional `render:` line.
inline std::string WallScene(const std::string& center, const std::string& color,
                             const std::string& render = "") {
    return "name: low-wall\nfloor: {min: [-2.5, -1.5], max: [2.5, 1.5]}\n"
           "start: {x: -2.0, y: 0, heading_deg: 0}\ngoal: {x: 2.0, y: 0, heading_deg: 0}\n"
           "obstacles:\n  - box: {center: " +
           center + ", size: [0.2, 3.0, 0.25]}\n" +
           (color.empty() ? "" : "    color: " + color + "\n") +
           "seed: 1\nplanner: {milestones: 80}\n" + (render.empty() ? "" : render + "\n") +
           "expected: {behaviours: [walk, jump, walk]}\n";
}

inline nlohmann::json ReadJson(const std::filesystem::path& p) {
    return nlohmann::json::parse(core::ReadFile(p));
}

}  // namespace mocapnav::testing
