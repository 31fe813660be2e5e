#pragma once
// Where the motion-capture data comes from: the CMU folder, and whether to add the extra
// clips (non-commercial / research-only licences). The CLI binds its options to this.

#include <filesystem>
#include <string>
#include <vector>

#include "mocap/clip_library.h"

namespace mocapnav::scenario {

struct DataOptions {
    std::string mocap;        // --mocap DIR (the CMU folder)
    bool with_extra = false;  // --with-extra: add the non-CMU clips (non-commercial licences)
    std::string extra;        // --extra DIR

    // The folders to read, CMU first; throws InputError saying where to get the data.
    std::vector<std::pair<std::string, std::filesystem::path>> Folders() const;
    // One line for reports: which data was used, and its licence terms.
    std::string Describe() const;
    // Loads every clip of the chosen folders whose label is in `labels` (all when empty).
    std::vector<mocap::LibraryClip> Load(const std::vector<std::string>& labels = {}) const;
};

}  // namespace mocapnav::scenario
