#include "compare/frame_pairs.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "compare/noise_test.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "render/video_decoder.h"

namespace mocapnav::compare {
namespace {

namespace fs = std::filesystem;

std::string StatusOf(const FrameResult& f, const Tolerances& t) {
    if (f.noise) return t.noise.significant_fraction.Judge(f.noise->significant_fraction);
    const FrameMetrics& m = f.metrics;
    std::string s = "pass";
    for (const char* v : {t.fail_fraction.Judge(m.fail_fraction), t.psnr_db.Judge(m.psnr_db),
                          t.ssim.Judge(m.ssim), t.flip.Judge(m.flip)})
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

}  // namespace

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

namespace {

// Measures and judges one pair; `noise` holds both standard-error images in noise mode.
void Judge(FrameResult& f, const Rgb8Image& a, const Rgb8Image& b, const Tolerances& t,
           const StandardErrorImage* se_a, const StandardErrorImage* se_b, const fs::path& output,
           const std::string& label) {
    f.metrics = CompareFrames(a, b, t.pixel_threshold, t.masks);
    if (se_a && se_b) f.noise = NoiseTest(a, b, *se_a, *se_b, t.noise.test, t.masks);
    f.status = StatusOf(f, t);
    if (f.status == "fail" && !output.empty()) {
        const fs::path rel = fs::path("diff") / label / (fs::path(f.file).stem().string() + ".png");
        fs::create_directories((output / rel).parent_path());
        WriteDifferenceMap(a, b, std::max(0.1, 4 * t.pixel_threshold), output / rel);
        f.difference_map = rel.string();
    }
}

void SameSize(const Rgb8Image& a, const Rgb8Image& b, const fs::path& pa, const fs::path& pb) {
    if (a.width != b.width || a.height != b.height)
        throw core::InputError(
            {pb.string()}, fmt::format("size {}x{}, the baseline's {} is {}x{}", b.width, b.height,
                                       pa.string(), a.width, a.height));
}

}  // namespace

namespace {
std::string Extension(const fs::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e;
}
}  // namespace

bool IsVideo(const fs::path& p) {
    const std::string e = Extension(p);
    return e == ".mp4" || e == ".mkv" || e == ".mov" || e == ".webm" || e == ".avi";
}

bool IsImage(const fs::path& p) {
    const std::string e = Extension(p);
    return e == ".png" || e == ".exr" || e == ".jpg" || e == ".jpeg" || e == ".tif" || e == ".tiff";
}

bool IsScenario(const fs::path& d) {
    std::error_code ec;
    return core::IsFile(d / "metrics.json") || fs::is_directory(d / "frames", ec) ||
           core::IsFile(d / "motion.bvh") || core::IsFile(d / "render.json") ||
           core::IsFile(d / "video.mp4");
}

std::vector<FrameResult> CompareFrameFiles(const FramePairs& pairs, const Tolerances& t,
                                           const fs::path& output, const std::string& label) {
    std::vector<FrameResult> frames(pairs.size());
    tbb::parallel_for(size_t{0}, pairs.size(), [&](size_t i) {
        const auto& [pa, pb] = pairs[i];
        const Rgb8Image ia = ReadFrame(pa), ib = ReadFrame(pb);
        SameSize(ia, ib, pa, pb);
        FrameResult& f = frames[i];
        f.index = static_cast<int>(i);
        f.file = pa.filename().string();
        f.baseline = pa;
        f.candidate = pb;
        if (UseNoise(pa, pb, t.noise)) {
            const StandardErrorImage sa = ReadStandardError(StandardErrorPath(pa)),
                                     sb = ReadStandardError(StandardErrorPath(pb));
            Judge(f, ia, ib, t, &sa, &sb, output, label);
        } else {
            Judge(f, ia, ib, t, nullptr, nullptr, output, label);
        }
    });
    return frames;
}

std::vector<FrameResult> CompareVideos(const fs::path& pa, const fs::path& pb, const Tolerances& t,
                                       const fs::path& output, const std::string& label) {
    render::VideoDecoder da(pa), db(pb);
    if (da.width() != db.width() || da.height() != db.height())
        throw core::InputError({pb.string()},
                               fmt::format("size {}x{}, the baseline's {} is {}x{}", db.width(),
                                           db.height(), pa.string(), da.width(), da.height()));
    // Decoding is sequential; a batch of decoded pairs is then compared in parallel.
    constexpr size_t kBatch = 32;
    std::vector<FrameResult> frames;
    std::vector<Rgb8Image> batch_a(kBatch), batch_b(kBatch);
    const fs::path dir = output / "video_frames" / label;
    const auto save = [&](FrameResult& f, const Rgb8Image& a, const Rgb8Image& b) {
        fs::create_directories(dir);
        f.baseline = dir / ("baseline_" + f.file + ".png");
        f.candidate = dir / ("candidate_" + f.file + ".png");
        WriteFrame(a, f.baseline);
        WriteFrame(b, f.candidate);
    };
    // The worst frame is kept too, so a passing video still shows one.
    Rgb8Image worst_a, worst_b;
    long worst = -1;
    for (bool more = true; more;) {
        size_t n = 0;
        for (; n < kBatch; ++n) {
            Rgb8Image& ia = batch_a[n];
            Rgb8Image& ib = batch_b[n];
            const bool got_a = da.Next(ia.rgb), got_b = db.Next(ib.rgb);
            if (got_a != got_b) {
                // Count the rest of the longer one to say how many frames are missing.
                long extra = 1;
                std::vector<std::uint8_t> skip;
                while (got_a ? da.Next(skip) : db.Next(skip)) ++extra;
                const long have = static_cast<long>(frames.size() + n);
                throw core::InputError(fmt::format(
                    "{}: the {} has {} frames, the {} {}: frames {} to {} missing in the {}", label,
                    got_a ? "baseline" : "candidate", have + extra,
                    got_a ? "candidate" : "baseline", have, have, have + extra - 1,
                    got_a ? "candidate" : "baseline"));
            }
            if (!got_a) {
                more = false;
                break;
            }
            ia.width = ib.width = da.width();
            ia.height = ib.height = da.height();
        }
        const size_t first = frames.size();
        frames.resize(first + n);
        tbb::parallel_for(size_t{0}, n, [&](size_t i) {
            FrameResult& f = frames[first + i];
            f.index = static_cast<int>(first + i);
            f.file = fmt::format("frame_{:05d}", first + i);
            Judge(f, batch_a[i], batch_b[i], t, nullptr, nullptr, output, label);
            if (f.status != "pass" && !output.empty()) save(f, batch_a[i], batch_b[i]);
        });
        for (size_t i = 0; i < n; ++i) {
            const long k = static_cast<long>(first + i);
            if (worst < 0 || frames[static_cast<size_t>(k)].metrics.psnr_db <
                                 frames[static_cast<size_t>(worst)].metrics.psnr_db) {
                worst = k;
                worst_a = batch_a[i];
                worst_b = batch_b[i];
            }
        }
    }
    if (worst >= 0 && !output.empty() && frames[static_cast<size_t>(worst)].baseline.empty())
        save(frames[static_cast<size_t>(worst)], worst_a, worst_b);
    return frames;
}

}  // namespace mocapnav::compare
