#pragma once
// MANIFEST.tsv: the per-clip facts a BVH file cannot tell (unit, frames to skip, label, the
// real frame rate when the header is wrong, licence), one row per clip.

#include <filesystem>
#include <string>
#include <vector>

namespace mocapnav::mocap {

struct ManifestEntry {
    std::string file;         // file name in the manifest's folder
    std::string id;           // cmu_id or source_id
    std::string description;  // cmu_description or source_description
    std::string label;        // walk, run, jump, bend, other
    std::string skeleton;     // dialect as the manifest describes it
    std::string license;      // empty for CMU (the folder README gives its terms)
    std::string notes;
    double unit_to_m = 0.0;
    std::string unit_source;  // "manifest", "option" or how it was guessed (LoadClipAnywhere)
    double header_frame_time_s = 0.0;
    double effective_fps = 0.0;  // the true frame rate (16_01/16_02 headers are wrong)
    // Frame indices to drop: T-pose frames and dropouts ("0", "0,1" or empty).
    std::vector<int> skip_frames;
    // Approximate reference statistics from the manifest's author (NaN when absent).
    double ref_hips_height_m = 0.0;
    double ref_head_min_m = 0.0;
    double ref_ground_speed_mps = 0.0;
    double ref_net_turn_deg = 0.0;
    int line = 0;  // line in MANIFEST.tsv
};

struct Manifest {
    std::filesystem::path path;
    std::vector<ManifestEntry> entries;
    // The entry of a file name, or null.
    const ManifestEntry* Find(const std::string& file) const;
};

// Reads a MANIFEST.tsv; errors name the file, line and column.
Manifest ReadManifest(const std::filesystem::path& path);

}  // namespace mocapnav::mocap
