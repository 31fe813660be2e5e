#include "scenario/data_source.h"

#include <fmt/format.h>

namespace mocapnav::scenario {

std::vector<std::pair<std::string, std::filesystem::path>> DataOptions::Folders() const {
    std::vector<std::pair<std::string, std::filesystem::path>> out;
    const std::filesystem::path cmu = mocap::ResolveMocapDir(mocap);
    out.emplace_back("cmu", cmu);
    if (with_extra || !extra.empty()) out.emplace_back("extra", mocap::ResolveExtraDir(extra, cmu));
    return out;
}

std::string DataOptions::Describe() const {
    const auto folders = Folders();
    std::string s =
        fmt::format("CMU Graphics Lab Motion Capture Database ({})", folders[0].second.string());
    if (folders.size() > 1) {
        s += fmt::format(
            " + extra clips ({}: Bandai Namco Research Motion Dataset 2, CC BY-NC 4.0; "
            "SFU Motion Capture Database, research use only)",
            folders[1].second.string());
    }
    return s;
}

std::vector<mocap::LibraryClip> DataOptions::Load(const std::vector<std::string>& labels) const {
    std::vector<mocap::LibraryClip> all;
    for (const auto& [name, dir] : Folders()) {
        auto clips = mocap::LoadCollection(dir, name, labels);
        for (auto& c : clips) all.push_back(std::move(c));
    }
    return all;
}

}  // namespace mocapnav::scenario
