#pragma once
// Where the motion-capture data comes from: the collections to use (CMU, ACCAD, the extra
// clips under non-commercial / research-only licences) and their folders. The CLI binds its
// options to this.

#include <filesystem>
#include <string>
#include <vector>

#include "mocap/clip_library.h"

namespace mocapnav::scenario {

struct DataOptions {
    std::string mocap;        // --mocap DIR (the CMU folder)
    std::string data;         // --data LIST ("cmu", "cmu,accad", ...); "": the default set
    std::string accad;        // --accad DIR
    bool with_extra = false;  // --with-extra: add the extra clips (non-commercial licences)
    std::string extra;        // --extra DIR

    // The folders to read, CMU first (the character is a CMU clip). The default set is CMU
    // and, when its folder is found, ACCAD (CC BY 3.0); an explicit --data names them, and a
    // folder it names that is missing is an InputError saying where to get it.
    std::vector<std::pair<std::string, std::filesystem::path>> Folders() const;
    // One line for reports: which data was used, with each collection's licence and credit.
    std::string Describe() const;
    // Loads every clip of the chosen folders whose label is in `labels` (all when empty).
    std::vector<mocap::LibraryClip> Load(const std::vector<std::string>& labels = {}) const;
};

}  // namespace mocapnav::scenario
