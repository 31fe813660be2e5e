#include "compare/comparison.h"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include "compare/scenario_checks.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/stage.h"
#include "render/embree_isa.h"

namespace mocapnav::compare {
namespace {

namespace fs = std::filesystem;

enum class Kind { kImage, kFrames, kScenario, kBatch };

const char* KindName(Kind k) {
    switch (k) {
        case Kind::kImage:
            return "an image";
        case Kind::kFrames:
            return "a folder of frames";
        case Kind::kScenario:
            return "a scenario folder";
        case Kind::kBatch:
            return "a batch output folder";
    }
    return "?";
}

bool IsImage(const fs::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e == ".png" || e == ".exr" || e == ".jpg" || e == ".jpeg" || e == ".tif" || e == ".tiff";
}

bool IsScenario(const fs::path& d) {
    return fs::exists(d / "metrics.json") || fs::is_directory(d / "frames") ||
           fs::exists(d / "motion.bvh");
}

std::vector<fs::path> Images(const fs::path& dir) {
    std::vector<fs::path> out;
    if (!fs::is_directory(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && IsImage(e.path())) out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

Kind Classify(const fs::path& p, const char* side) {
    if (!fs::exists(p))
        throw core::InputError({p.string()}, fmt::format("{}: no such file or folder", side));
    if (!fs::is_directory(p)) {
        if (!IsImage(p)) throw core::InputError({p.string()}, "not an image, nor an output folder");
        return Kind::kImage;
    }
    if (IsScenario(p)) return Kind::kScenario;
    for (const auto& e : fs::directory_iterator(p))
        if (e.is_directory() && IsScenario(e.path())) return Kind::kBatch;
    if (!Images(p).empty()) return Kind::kFrames;
    throw core::InputError({p.string()}, "holds no frames, scenario or batch output");
}

// One measure's worst frame, judged.
template <typename Get>
Check FrameCheck(const std::string& name, const std::vector<FrameResult>& frames,
                 const Level& level, Get get, const char* format) {
    Check c;
    c.name = name;
    if (frames.empty()) return c;
    const auto worse = [&](const FrameResult& a, const FrameResult& b) {
        return level.higher_is_better ? get(a) < get(b) : get(a) > get(b);
    };
    const FrameResult& w = *std::max_element(
        frames.begin(), frames.end(), [&](const auto& a, const auto& b) { return worse(b, a); });
    c.status = level.Judge(get(w));
    c.message = fmt::format("worst {} at frame {} ({}); warn {}, fail {}",
                            fmt::format(fmt::runtime(format), get(w)), w.index, w.file,
                            fmt::format(fmt::runtime(format), level.warn),
                            fmt::format(fmt::runtime(format), level.fail));
    return c;
}

std::string StatusOf(const FrameResult& f, const Tolerances& t) {
    if (f.noise) return t.noise.significant_fraction.Judge(f.noise->significant_fraction);
    const FrameMetrics& m = f.metrics;
    std::string s = "pass";
    for (const char* v : {t.fail_fraction.Judge(m.fail_fraction), t.psnr_db.Judge(m.psnr_db),
                          t.ssim.Judge(m.ssim), t.perceptual_fraction.Judge(m.perceptual_fraction)})
        s = Worse(s, v);
    return s;
}

// Whether a frame pair is tested against its noise: "on" needs both standard-error images.
bool UseNoise(const fs::path& a, const fs::path& b, const NoiseTolerance& n) {
    if (n.mode == "off") return false;
    const bool both = fs::exists(StandardErrorPath(a)) && fs::exists(StandardErrorPath(b));
    if (n.mode == "on" && !both)
        throw core::InputError(
            {(fs::exists(StandardErrorPath(a)) ? StandardErrorPath(b) : StandardErrorPath(a))
                 .string()},
            "noise mode 'on' needs a standard-error image of every frame (render --variance)");
    return both;
}

using FramePairs = std::vector<std::pair<fs::path, fs::path>>;

// The frames of both sides, paired by file name; frames on one side only are bad input.
FramePairs PairByName(const std::vector<fs::path>& a, const std::vector<fs::path>& b,
                      const std::string& label) {
    std::map<std::string, fs::path> in_b;
    for (const auto& p : b) in_b[p.filename().string()] = p;
    FramePairs pairs;
    std::vector<std::string> only_a, only_b;
    for (const auto& p : a) {
        const auto it = in_b.find(p.filename().string());
        if (it == in_b.end()) {
            only_a.push_back(p.filename().string());
            continue;
        }
        pairs.emplace_back(p, it->second);
        in_b.erase(it);
    }
    for (const auto& [name, path] : in_b) only_b.push_back(name);
    if (!only_a.empty() || !only_b.empty())
        throw core::InputError(
            fmt::format("{}: frames missing in the candidate: [{}]; missing in the baseline: [{}]",
                        label, fmt::join(only_a, ", "), fmt::join(only_b, ", ")));
    return pairs;
}

std::vector<FrameResult> CompareFramePairs(const FramePairs& pairs, const Tolerances& t,
                                           const fs::path& output, const std::string& label) {
    std::vector<FrameResult> frames(pairs.size());
    tbb::parallel_for(size_t{0}, pairs.size(), [&](size_t i) {
        const auto& [pa, pb] = pairs[i];
        const Rgb8Image ia = ReadFrame(pa), ib = ReadFrame(pb);
        if (ia.width != ib.width || ia.height != ib.height)
            throw core::InputError({pb.string()},
                                   fmt::format("size {}x{}, the baseline's {} is {}x{}", ib.width,
                                               ib.height, pa.string(), ia.width, ia.height));
        FrameResult& f = frames[i];
        f.index = static_cast<int>(i);
        f.file = pa.filename().string();
        f.baseline = pa;
        f.candidate = pb;
        f.metrics = CompareFrames(ia, ib, t.pixel_threshold, t.masks);
        if (UseNoise(pa, pb, t.noise))
            f.noise = NoiseTest(ia, ib, ReadStandardError(StandardErrorPath(pa)),
                                ReadStandardError(StandardErrorPath(pb)), t.noise.test, t.masks);
        f.status = StatusOf(f, t);
        if (f.status == "fail" && !output.empty()) {
            const fs::path rel = fs::path("diff") / label / (pa.stem().string() + ".png");
            fs::create_directories((output / rel).parent_path());
            WriteDifferenceMap(ia, ib, std::max(0.1, 4 * t.pixel_threshold), output / rel);
            f.difference_map = rel.string();
        }
    });
    return frames;
}

ScenarioComparison CompareOne(const std::string& name, const FramePairs& pairs, const Tolerances& t,
                              const fs::path& output) {
    ScenarioComparison s;
    s.name = name;
    s.tolerances = t;
    s.frames = CompareFramePairs(pairs, t, output, name);
    const auto& f = s.frames;
    if (!f.empty() && f.front().noise) {
        // The fixed-threshold measures only describe the noise here: reported, not judged.
        s.checks.push_back(FrameCheck(
            "frames.noise_significant_fraction", f, t.noise.significant_fraction,
            [](const FrameResult& r) { return r.noise ? r.noise->significant_fraction : 0.0; },
            "{:.6f}"));
        return s;
    }
    s.checks.push_back(FrameCheck(
        "frames.fail_fraction", f, t.fail_fraction,
        [](const FrameResult& r) { return r.metrics.fail_fraction; }, "{:.5f}"));
    s.checks.push_back(FrameCheck(
        "frames.psnr_db", f, t.psnr_db, [](const FrameResult& r) { return r.metrics.psnr_db; },
        "{:.2f}"));
    s.checks.push_back(FrameCheck(
        "frames.ssim", f, t.ssim, [](const FrameResult& r) { return r.metrics.ssim; }, "{:.5f}"));
    s.checks.push_back(FrameCheck(
        "frames.perceptual_fraction", f, t.perceptual_fraction,
        [](const FrameResult& r) { return r.metrics.perceptual_fraction; }, "{:.5f}"));
    return s;
}

// The Embree ISA that rendered a candidate folder, as it records it; "" when it does not.
std::string RecordedIsa(const fs::path& dir) {
    for (const auto& [file, pointer] : {std::pair{"metrics.json", "/render/embree_isa"},
                                        std::pair{"render.json", "/embree_isa"}}) {
        const fs::path p = dir / file;
        if (!core::IsFile(p)) continue;
        try {
            const auto j = nlohmann::json::parse(core::ReadFile(p));
            const auto ptr = nlohmann::json::json_pointer(pointer);
            if (j.contains(ptr) && j[ptr].is_string()) return j[ptr].get<std::string>();
        } catch (const std::exception&) {
            // An unreadable record is the scenario checks' to report; the ISA falls back.
        }
    }
    return "";
}

std::string HostName() {
    char name[256] = {};
    return gethostname(name, sizeof name - 1) == 0 ? name : "";
}

void Finish(ScenarioComparison& s) {
    for (const Check& c : s.checks) s.status = Worse(s.status, c.status);
}

}  // namespace

std::string Worse(const std::string& a, const std::string& b) {
    const auto rank = [](const std::string& s) { return s == "fail" ? 2 : s == "warn" ? 1 : 0; };
    return rank(a) >= rank(b) ? a : b;
}

Comparison Compare(const CompareOptions& o) {
    const core::Stopwatch watch;
    const Kind ka = Classify(o.baseline, "baseline"), kb = Classify(o.candidate, "candidate");
    if (ka != kb)
        throw core::InputError(fmt::format("the baseline {} is {}, the candidate {} is {}",
                                           o.baseline.string(), KindName(ka), o.candidate.string(),
                                           KindName(kb)));
    if (!o.output.empty()) fs::create_directories(o.output);
    Comparison result;
    const std::string machine = o.machine.empty() ? HostName() : o.machine;
    const std::string own_isa = render::IsaName(render::ResolveIsa("auto"));
    std::map<std::string, std::string> isa_of;
    const auto tolerances = [&](const std::string& name, const fs::path& candidate_dir) {
        const std::string recorded = RecordedIsa(candidate_dir);
        const std::string& isa = isa_of[name] = recorded.empty() ? own_isa : recorded;
        return o.tolerances.For(name, {isa, machine});
    };
    const auto scenario = [&](const std::string& name, const fs::path& a, const fs::path& b) {
        const Tolerances t = tolerances(name, b);
        ScenarioComparison s = CompareOne(
            name, PairByName(Images(a / "frames"), Images(b / "frames"), name), t, o.output);
        for (Check& c : ScenarioChecks(a, b, t)) s.checks.push_back(std::move(c));
        Finish(s);
        return s;
    };
    if (ka == Kind::kImage) {
        // Two single images pair whatever their names.
        const std::string name = o.baseline.stem().string();
        ScenarioComparison s =
            CompareOne(name, {{o.baseline, o.candidate}},
                       tolerances(name, o.candidate.parent_path().parent_path()), o.output);
        Finish(s);
        result.scenarios.push_back(std::move(s));
    } else if (ka == Kind::kFrames) {
        const std::string name = o.baseline.filename().string();
        ScenarioComparison s =
            CompareOne(name, PairByName(Images(o.baseline), Images(o.candidate), name),
                       tolerances(name, o.candidate.parent_path()), o.output);
        Finish(s);
        result.scenarios.push_back(std::move(s));
    } else if (ka == Kind::kScenario) {
        result.scenarios.push_back(
            scenario(o.baseline.filename().string(), o.baseline, o.candidate));
    } else {
        std::set<std::string> names;
        for (const fs::path& side : {o.baseline, o.candidate})
            for (const auto& e : fs::directory_iterator(side))
                if (e.is_directory() && IsScenario(e.path()))
                    names.insert(e.path().filename().string());
        for (const std::string& name : names) {
            const fs::path a = o.baseline / name, b = o.candidate / name;
            if (!IsScenario(a) || !IsScenario(b)) {
                ScenarioComparison s;
                s.name = name;
                s.checks.push_back(
                    {"scenario", "fail",
                     fmt::format("only in the {}", IsScenario(a) ? "baseline" : "candidate")});
                Finish(s);
                result.scenarios.push_back(std::move(s));
                continue;
            }
            result.scenarios.push_back(scenario(name, a, b));
        }
    }
    result.machine = machine;
    for (ScenarioComparison& s : result.scenarios) {
        s.isa = isa_of[s.name];
        result.status = Worse(result.status, s.status);
    }
    result.seconds = watch.Elapsed();
    return result;
}

}  // namespace mocapnav::compare
