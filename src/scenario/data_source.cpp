#include "scenario/data_source.h"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"

namespace mocapnav::scenario {
namespace {

std::vector<std::string> SplitList(const std::string& list) {
    std::vector<std::string> out;
    std::stringstream in(list);
    for (std::string item; std::getline(in, item, ',');) {
        item.erase(0, item.find_first_not_of(' '));
        item.erase(item.find_last_not_of(' ') + 1);
        if (!item.empty()) out.push_back(item);
    }
    return out;
}

}  // namespace

std::vector<std::pair<std::string, std::filesystem::path>> DataOptions::Folders() const {
    std::vector<std::string> names = SplitList(data);
    for (const std::string& n : names) {
        if (n != "cmu" && n != "accad" && n != "extra")
            throw core::InputError(fmt::format(
                "--data {}: '{}' is not a collection; expected a comma-separated list of cmu, "
                "accad and extra",
                data, n));
    }
    if (!names.empty() && std::find(names.begin(), names.end(), "cmu") == names.end())
        throw core::InputError(
            fmt::format("--data {}: must include cmu (the character and the paper's clips)", data));
    const bool explicit_set = !names.empty();
    if (!explicit_set) names = {"cmu", "accad"};
    if ((with_extra || !extra.empty()) &&
        std::find(names.begin(), names.end(), "extra") == names.end())
        names.push_back("extra");

    std::vector<std::pair<std::string, std::filesystem::path>> out;
    const std::filesystem::path cmu = mocap::ResolveMocapDir(mocap);
    out.emplace_back("cmu", cmu);
    for (const std::string& n : names) {
        if (n == "accad") {
            std::string looked;
            const std::filesystem::path dir =
                mocap::FindCollectionDir(accad, "MOCAPNAV_ACCAD", "accad", cmu, &looked);
            if (!dir.empty()) {
                out.emplace_back("accad", dir);
            } else if (explicit_set || !accad.empty()) {
                throw core::InputError(fmt::format(
                    "the ACCAD clips were not found: looked at {}; pass --accad DIR (the ACCAD "
                    "Open Motion Project's BVH files with a MANIFEST.tsv, CC BY 3.0, from "
                    "https://accad.osu.edu/research/motion-lab/mocap-system-and-data), or --data "
                    "cmu",
                    looked));
            }
        } else if (n == "extra") {
            out.emplace_back("extra", mocap::ResolveExtraDir(extra, cmu));
        }
    }
    return out;
}

std::string DataOptions::Describe() const {
    std::string s;
    for (const auto& [name, dir] : Folders()) {
        if (!s.empty()) s += " + ";
        if (name == "cmu") {
            s += fmt::format("CMU Graphics Lab Motion Capture Database ({})", dir.string());
        } else if (name == "accad") {
            s += fmt::format(
                "ACCAD Open Motion Project ({}: Open Motion Project by ACCAD/The Ohio State "
                "University, https://accad.osu.edu/research/motion-lab/mocap-system-and-data, "
                "CC BY 3.0; retargeted and blended here)",
                dir.string());
        } else {
            s += fmt::format(
                "extra clips ({}: Bandai Namco Research Motion Dataset 2, CC BY-NC 4.0; "
                "SFU Motion Capture Database, research use only)",
                dir.string());
        }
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
