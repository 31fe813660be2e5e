#include "app/data_options.h"

#include <fmt/format.h>

namespace mocapnav::app {

void DataOptions::AddTo(CLI::App& cmd) {
    cmd.add_option("--mocap", mocap,
                   "CMU clip folder with MANIFEST.tsv (default: $MOCAPNAV_MOCAP, then data/cmu)");
    cmd.add_flag("--with-extra", with_extra,
                 "also use the extra clips (Bandai Namco CC BY-NC 4.0, SFU research-only): not for "
                 "commercial use");
    cmd.add_option(
        "--extra", extra,
        "extra clip folder (default: $MOCAPNAV_EXTRA, then 'extra' beside the CMU folder)");
}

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

}  // namespace mocapnav::app
