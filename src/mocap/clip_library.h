#pragma once
// Finding the motion-capture data and loading clips with their manifest facts applied.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mocap/clip.h"
#include "mocap/manifest.h"

namespace mocapnav::mocap {

// The CMU folder: `option` (--mocap) if given, else $MOCAPNAV_MOCAP, else the project's
// default data/cmu (linked to ../shared/mocap/cmu by the ci scripts). Throws InputError that
// says what was looked at and where to get the data when none holds a MANIFEST.tsv.
std::filesystem::path ResolveMocapDir(const std::string& option);
// The extra (non-CMU, non-commercial licence) folder: `option`, else $MOCAPNAV_EXTRA, else
// "extra" beside the CMU folder's real path, else data/extra.
std::filesystem::path ResolveExtraDir(const std::string& option,
                                      const std::filesystem::path& cmu_dir);
// A collection folder named `folder` ("accad", "extra"): `option`, else $`env`, else beside the
// CMU folder's real path, else data/`folder`; empty when none holds a MANIFEST.tsv. `looked`
// receives the first place looked at.
std::filesystem::path FindCollectionDir(const std::string& option, const char* env,
                                        const std::string& folder,
                                        const std::filesystem::path& cmu_dir,
                                        std::string* looked = nullptr);

// A clip of a collection with the manifest row it was loaded by.
struct LibraryClip {
    std::string collection;  // "cmu" or "extra"
    ManifestEntry entry;
    std::filesystem::path path;
    Clip clip;
};

// Loads one BVH with its manifest facts: unit, true frame rate, frames to skip. A clip of
// fewer than `min_frames` frames is an InputError (a rest pose has one).
Clip LoadClip(const std::filesystem::path& bvh, const ManifestEntry& entry, int min_frames = 2);
// Loads one BVH with no manifest at hand: looks for MANIFEST.tsv beside the file, else
// infers the unit from the skeleton (the rest pose's leg length; the root's height when the
// skeleton does not map) unless unit_to_m > 0 is given. `used` receives the entry applied
// (label "unknown" when guessed; unit_source says how the unit was found).
Clip LoadClipAnywhere(const std::filesystem::path& bvh, double unit_to_m,
                      ManifestEntry* used = nullptr, int min_frames = 2);

// Loads every clip of a manifest folder (in parallel; the order is the manifest's), keeping
// the rows whose label is in `labels` (all when empty).
std::vector<LibraryClip> LoadCollection(const std::filesystem::path& dir,
                                        const std::string& collection,
                                        const std::vector<std::string>& labels = {});

}  // namespace mocapnav::mocap
