#include "compare/comparison.h"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include "compare/frame_pairs.h"
#include "compare/scenario_checks.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/stage.h"
#include "render/embree_isa.h"

namespace mocapnav::compare {
namespace {

namespace fs = std::filesystem;

enum class Kind { kImage, kVideo, kFrames, kScenario, kBatch };

const char* KindName(Kind k) {
    switch (k) {
        case Kind::kImage:
            return "an image";
        case Kind::kVideo:
            return "a video";
        case Kind::kFrames:
            return "a folder of frames";
        case Kind::kScenario:
            return "a scenario folder";
        case Kind::kBatch:
            return "a batch output folder";
    }
    return "?";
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
        if (IsVideo(p)) return Kind::kVideo;
        if (!IsImage(p))
            throw core::InputError({p.string()}, "not an image or a video, nor an output folder");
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

ScenarioComparison CompareOne(const std::string& name, std::vector<FrameResult> frames,
                              const Tolerances& t) {
    ScenarioComparison s;
    s.name = name;
    s.tolerances = t;
    s.frames = std::move(frames);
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
        "frames.flip", f, t.flip, [](const FrameResult& r) { return r.metrics.flip; }, "{:.5f}"));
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

namespace {

// One comparison's state: the options, the machine, and the ISA each scenario was judged by.
class Comparer {
  public:
    explicit Comparer(const CompareOptions& o)
        : o_(o),
          machine_(o.machine.empty() ? HostName() : o.machine),
          own_isa_(render::IsaName(render::ResolveIsa("auto"))) {}

    const std::string& machine() const { return machine_; }
    const std::string& IsaOf(const std::string& name) { return isa_of_[name]; }

    // Two single files (images or videos) pair whatever their names.
    ScenarioComparison Files(Kind kind) {
        const std::string name = o_.baseline.stem().string();
        const Tolerances t =
            For(name, kind == Kind::kImage ? o_.candidate.parent_path().parent_path()
                                           : o_.candidate.parent_path());
        ScenarioComparison s =
            CompareOne(name,
                       kind == Kind::kImage
                           ? CompareFrameFiles({{o_.baseline, o_.candidate}}, t, o_.output, name)
                           : CompareVideos(o_.baseline, o_.candidate, t, o_.output, name),
                       t);
        Finish(s);
        return s;
    }

    // Two folders of frames, paired by name.
    ScenarioComparison FrameFolders() {
        const std::string name = o_.baseline.filename().string();
        const Tolerances t = For(name, o_.candidate.parent_path());
        ScenarioComparison s = CompareOne(
            name,
            CompareFrameFiles(PairByName(Images(o_.baseline), Images(o_.candidate), name), t,
                              o_.output, name),
            t);
        Finish(s);
        return s;
    }

    // Two scenario folders: their frames (else their videos, for a run with --no-frames) and
    // their scenario checks.
    ScenarioComparison Scenario(const std::string& name, const fs::path& a, const fs::path& b) {
        const Tolerances t = For(name, b);
        const bool videos = Images(a / "frames").empty() && Images(b / "frames").empty() &&
                            core::IsFile(a / "video.mp4") && core::IsFile(b / "video.mp4");
        ScenarioComparison s = CompareOne(
            name,
            videos ? CompareVideos(a / "video.mp4", b / "video.mp4", t, o_.output, name)
                   : CompareFrameFiles(PairByName(Images(a / "frames"), Images(b / "frames"), name),
                                       t, o_.output, name),
            t);
        for (Check& c : ScenarioChecks(a, b, t)) s.checks.push_back(std::move(c));
        Finish(s);
        return s;
    }

    // Two batch folders: every scenario either holds, a scenario only one holds failing.
    void Batches(std::vector<ScenarioComparison>& out) {
        std::set<std::string> names;
        for (const fs::path& side : {o_.baseline, o_.candidate})
            for (const auto& e : fs::directory_iterator(side))
                if (e.is_directory() && IsScenario(e.path()))
                    names.insert(e.path().filename().string());
        for (const std::string& name : names) {
            const fs::path a = o_.baseline / name, b = o_.candidate / name;
            if (IsScenario(a) && IsScenario(b)) {
                out.push_back(Scenario(name, a, b));
                continue;
            }
            ScenarioComparison s;
            s.name = name;
            s.checks.push_back(
                {"scenario", "fail",
                 fmt::format("only in the {}", IsScenario(a) ? "baseline" : "candidate")});
            Finish(s);
            out.push_back(std::move(s));
        }
    }

  private:
    // The tolerances for a scenario, by the ISA its candidate recorded (else this machine's).
    Tolerances For(const std::string& name, const fs::path& candidate_dir) {
        const std::string recorded = RecordedIsa(candidate_dir);
        const std::string& isa = isa_of_[name] = recorded.empty() ? own_isa_ : recorded;
        return o_.tolerances.For(name, {isa, machine_});
    }

    const CompareOptions& o_;
    const std::string machine_, own_isa_;
    std::map<std::string, std::string> isa_of_;
};

}  // namespace

Comparison Compare(const CompareOptions& o) {
    const core::Stopwatch watch;
    const Kind ka = Classify(o.baseline, "baseline"), kb = Classify(o.candidate, "candidate");
    if (ka != kb)
        throw core::InputError(fmt::format("the baseline {} is {}, the candidate {} is {}",
                                           o.baseline.string(), KindName(ka), o.candidate.string(),
                                           KindName(kb)));
    if (!o.output.empty()) fs::create_directories(o.output);
    Comparison result;
    Comparer comparer(o);
    if (ka == Kind::kImage || ka == Kind::kVideo) {
        result.scenarios.push_back(comparer.Files(ka));
    } else if (ka == Kind::kFrames) {
        result.scenarios.push_back(comparer.FrameFolders());
    } else if (ka == Kind::kScenario) {
        result.scenarios.push_back(
            comparer.Scenario(o.baseline.filename().string(), o.baseline, o.candidate));
    } else {
        comparer.Batches(result.scenarios);
    }
    result.machine = comparer.machine();
    result.baseline = o.baseline.string();
    result.candidate = o.candidate.string();
    for (ScenarioComparison& s : result.scenarios) {
        s.isa = comparer.IsaOf(s.name);
        result.status = Worse(result.status, s.status);
    }
    result.seconds = watch.Elapsed();
    return result;
}

}  // namespace mocapnav::compare
