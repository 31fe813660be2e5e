#include "mocap/clip_library.h"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "core/build_info.h"
#include "core/error.h"
#include "core/log.h"
#include "mocap/body_parts.h"
#include "mocap/structural_mapping.h"

namespace mocapnav::mocap {
namespace fs = std::filesystem;

namespace {

bool HasManifest(const fs::path& dir) { return fs::exists(dir / "MANIFEST.tsv"); }

std::string Env(const char* name) {
    const char* v = std::getenv(name);
    return v ? std::string(v) : std::string();
}

// Root height in file units of the first motion frames decides the unit: CMU units put the
// hips near 17, centimetres near 90, inches near 35. Only for skeletons that do not map: it
// fails on any motion that is not upright.
double GuessUnitFromRootHeight(const BvhDocument& doc) {
    const Skeleton s = Skeleton::FromRaw(doc.root);
    int hips = -1;
    for (int j = 0; j < s.num_joints() && hips < 0; ++j) {
        if (s.channels(j).position[1] >= 0) hips = j;
    }
    if (hips < 0 || doc.num_frames == 0) return 0.056444;
    const int row = std::min(doc.num_frames - 1, 1);
    const double y = std::abs(
        doc.motion[static_cast<size_t>(row * doc.num_channels + s.channels(hips).position[1])]);
    if (y > 60) return 0.01;
    if (y > 25) return 0.0254;
    if (y > 5) return 0.056444;
    return 1.0;
}

}  // namespace

fs::path ResolveMocapDir(const std::string& option) {
    std::vector<std::string> tried;
    auto check = [&](const fs::path& dir, const std::string& how) -> bool {
        if (HasManifest(dir)) return true;
        tried.push_back(fmt::format("{} {} ({})", how, dir.string(),
                                    fs::exists(dir) ? "has no MANIFEST.tsv" : "does not exist"));
        return false;
    };
    if (!option.empty()) {
        if (check(option, "--mocap")) return option;
    } else if (const std::string env = Env("MOCAPNAV_MOCAP"); !env.empty()) {
        if (check(env, "$MOCAPNAV_MOCAP")) return env;
    } else {
        const fs::path def = core::DefaultDataDir() / "cmu";
        if (check(def, "default")) return def;
    }
    throw core::InputError(fmt::format(
        "no motion-capture data: looked at {}.\n"
        "  mocapnav needs the CMU clips listed in a MANIFEST.tsv (label, unit, frames to skip per "
        "file).\n"
        "  In this repository's checkout, ci/demo and ci/test link data/cmu to "
        "../shared/mocap/cmu.\n"
        "  Elsewhere: download the CMU Graphics Lab Motion Capture Database BVH conversions\n"
        "  (http://mocap.cs.cmu.edu, BVH by cgspeed/B. Hahne), put them with a MANIFEST.tsv in a "
        "folder,\n"
        "  and pass --mocap DIR or set MOCAPNAV_MOCAP=DIR.",
        fmt::join(tried, "; ")));
}

fs::path FindCollectionDir(const std::string& option, const char* env, const std::string& folder,
                           const fs::path& cmu_dir, std::string* looked) {
    std::vector<fs::path> candidates;
    if (!option.empty()) {
        candidates.push_back(option);
    } else {
        if (const std::string e = Env(env); !e.empty()) candidates.push_back(e);
        std::error_code ec;
        const fs::path real = fs::weakly_canonical(cmu_dir, ec);
        candidates.push_back((ec ? cmu_dir : real).parent_path() / folder);
        candidates.push_back(core::DefaultDataDir() / folder);
    }
    if (looked) *looked = candidates.front().string();
    for (const fs::path& c : candidates) {
        if (HasManifest(c)) return c;
    }
    return {};
}

fs::path ResolveExtraDir(const std::string& option, const fs::path& cmu_dir) {
    std::string looked;
    const fs::path dir = FindCollectionDir(option, "MOCAPNAV_EXTRA", "extra", cmu_dir, &looked);
    if (dir.empty()) {
        throw core::InputError(fmt::format(
            "the extra clips (--with-extra) were not found: looked at {}; pass --extra DIR",
            looked));
    }
    return dir;
}

Clip LoadClip(const fs::path& bvh, const ManifestEntry& entry, int min_frames) {
    BvhDocument doc = ReadBvhFile(bvh);
    const double header_dt = doc.frame_time_s;
    Clip clip = ClipFromDocument(std::move(doc), bvh.stem().string(), entry.unit_to_m);
    if (entry.effective_fps > 0) {
        const double true_dt = 1.0 / entry.effective_fps;
        if (std::abs(true_dt - header_dt) > 0.01 * true_dt) {
            core::Log().debug("{}: header Frame Time {} s overridden by the manifest's {} fps",
                              bvh.string(), header_dt, entry.effective_fps);
        }
        clip.frame_time_s = true_dt;
    }
    for (int f : entry.skip_frames) {
        if (f < 0 || f >= clip.num_frames()) {
            throw core::InputError({bvh.string()},
                                   fmt::format("manifest line {} skips frame {} of a {}-frame clip",
                                               entry.line, f, clip.num_frames()));
        }
    }
    if (!entry.skip_frames.empty()) clip = clip.WithoutFrames(entry.skip_frames);
    if (clip.num_frames() < min_frames)
        throw core::InputError({bvh.string()},
                               fmt::format("clip has {} frames of motion, fewer than {}",
                                           clip.num_frames(), min_frames));
    return clip;
}

Clip LoadClipAnywhere(const fs::path& bvh, double unit_to_m, ManifestEntry* used, int min_frames) {
    ManifestEntry entry;
    const fs::path manifest_path = bvh.parent_path() / "MANIFEST.tsv";
    bool found = false;
    if (unit_to_m <= 0 && fs::exists(manifest_path)) {
        const Manifest m = ReadManifest(manifest_path);
        if (const ManifestEntry* e = m.Find(bvh.filename().string())) {
            entry = *e;
            found = true;
        }
    }
    if (!found) {
        const BvhDocument doc = ReadBvhFile(bvh);
        entry.file = bvh.filename().string();
        entry.id = bvh.stem().string();
        entry.label = "unknown";
        entry.unit_to_m = unit_to_m;
        entry.unit_source = unit_to_m > 0 ? "option" : "";
        if (unit_to_m <= 0) {
            // From the skeleton, not the motion: the rest pose's leg length.
            const Skeleton s = Skeleton::FromRaw(doc.root);
            const MappingAttempt m = TryMapBodyParts(s);
            const double from_legs = m.map ? GuessUnitFromSkeleton(s, *m.map) : 0;
            entry.unit_to_m = from_legs > 0 ? from_legs : GuessUnitFromRootHeight(doc);
            entry.unit_source = from_legs > 0 ? "guessed from the leg length in the rest pose"
                                              : "guessed from the root height";
            core::Log().warn("{}: no manifest row; unit {} m {} (use --unit-to-m)", bvh.string(),
                             entry.unit_to_m, entry.unit_source);
        }
    }
    if (entry.unit_source.empty()) entry.unit_source = "manifest";
    if (used) *used = entry;
    return LoadClip(bvh, entry, min_frames);
}

std::vector<LibraryClip> LoadCollection(const fs::path& dir, const std::string& collection,
                                        const std::vector<std::string>& labels) {
    const Manifest manifest = ReadManifest(dir / "MANIFEST.tsv");
    std::vector<const ManifestEntry*> rows;
    for (const ManifestEntry& e : manifest.entries) {
        if (labels.empty() || std::find(labels.begin(), labels.end(), e.label) != labels.end())
            rows.push_back(&e);
    }
    std::vector<LibraryClip> out(rows.size());
    tbb::parallel_for(size_t{0}, rows.size(), [&](size_t i) {
        if (core::InterruptRequested()) return;  // Ctrl-C: the clips left are not read
        out[i].collection = collection;
        out[i].entry = *rows[i];
        out[i].path = dir / rows[i]->file;
        out[i].clip = LoadClip(out[i].path, *rows[i]);
    });
    core::ThrowIfInterrupted();
    return out;
}

}  // namespace mocapnav::mocap
