#include "render/sequence.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/failpoint.h"
#include "core/palette.h"
#include "core/stage.h"
#include "render/character_view.h"
#include "render/lighting_cache.h"

namespace mocapnav::render {
namespace {

void PoseAt(const CharacterMotion& m, const SequenceSettings& s, int frame, DynamicShapes& out) {
    std::optional<Rgb> color;
    if (s.color_by_behaviour && !m.frame_labels.empty()) {
        const size_t i = std::min(static_cast<size_t>(frame), m.frame_labels.size() - 1);
        color = ToRgb(core::LabelColorLinear(m.frame_labels[i]));
    }
    m.pose(frame, color, out);
}

// Saves frames and feeds the encoder on its own thread; at most `kDepth` frames wait.
class FrameWriter {
  public:
    FrameWriter(const SequenceSettings& s, const std::filesystem::path& dir)
        : settings_(s), dir_(dir) {
        if (s.video) {
            // The MP4 for players, the WebM for any browser, the preview for pages.
            VideoSettings webm = s.video_settings, preview = s.video_settings;
            webm.format = VideoFormat::kWebmVp9;
            preview.format = VideoFormat::kAnimatedWebp;
            preview.max_width = 256;
            const int every = std::max(1, static_cast<int>(std::lround(s.video_settings.fps / 10)));
            preview.fps = s.video_settings.fps / every;
            for (auto [name, settings, keep] :
                 {std::tuple{"video.mp4", s.video_settings, 1}, std::tuple{"video.webm", webm, 1},
                  std::tuple{"preview.webp", preview, every}}) {
                encoders_.push_back({std::make_unique<VideoEncoder>(dir / name, s.image.width,
                                                                    s.image.height, settings),
                                     dir / name, keep});
            }
        }
        thread_ = std::thread([this] { Loop(); });
    }
    ~FrameWriter() {
        Close();
        if (thread_.joinable()) thread_.join();
    }
    void Push(int frame, Image image, Image standard_error) {
        std::unique_lock<std::mutex> lock(mutex_);
        space_.wait(lock, [&] { return queue_.size() < kDepth || error_; });
        if (error_) std::rethrow_exception(error_);
        queue_.push_back({frame, std::move(image), std::move(standard_error)});
        ready_.notify_one();
    }
    // Waits for every frame, finishes the video and rethrows a writer error.
    void Finish(SequenceReport& report) {
        Close();
        thread_.join();
        if (error_) std::rethrow_exception(error_);
        if (!encoders_.empty()) {
            const core::Stopwatch w;
            for (Encoder& e : encoders_) e.encoder->Finish();
            encode_s_ += w.Elapsed();
            report.video = encoders_[0].path;
            report.webm = encoders_[1].path;
            report.preview = encoders_[2].path;
        }
        report.write_s = write_s_;
        report.encode_s = encode_s_;
    }

  private:
    static constexpr size_t kDepth = 3;
    struct Item {
        int frame = 0;
        Image image, standard_error;
    };
    void Close() {
        std::lock_guard<std::mutex> lock(mutex_);
        closed_ = true;
        ready_.notify_all();
    }
    void Loop() {
        for (;;) {
            Item item;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                ready_.wait(lock, [&] { return !queue_.empty() || closed_; });
                if (queue_.empty()) return;
                item = std::move(queue_.front());
                queue_.pop_front();
                space_.notify_one();
            }
            try {
                const Image& image = item.image;
                if (settings_.write_frames) {
                    const core::Stopwatch w;
                    const auto name = fmt::format("frame_{:05d}", item.frame);
                    WriteImage(dir_ / "frames" / (name + "." + settings_.frame_format), image);
                    if (settings_.variance)
                        WriteStandardError(dir_ / "frames" / "variance" / (name + ".exr"),
                                           item.standard_error, settings_.image.spp);
                    write_s_ += w.Elapsed();
                }
                if (!encoders_.empty()) {
                    core::Failpoint("encode");
                    const core::Stopwatch w;
                    const auto pixels = ToSrgb8(image);
                    for (Encoder& e : encoders_)
                        if (encoded_ % e.keep_every == 0) e.encoder->AddFrame(pixels.data());
                    ++encoded_;
                    encode_s_ += w.Elapsed();
                }
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex_);
                error_ = std::current_exception();
                space_.notify_all();
                return;
            }
        }
    }

    const SequenceSettings& settings_;
    std::filesystem::path dir_;
    struct Encoder {
        std::unique_ptr<VideoEncoder> encoder;
        std::filesystem::path path;
        int keep_every = 1;  // every n-th frame
    };
    std::vector<Encoder> encoders_;
    int encoded_ = 0;
    std::thread thread_;
    std::mutex mutex_;
    std::condition_variable ready_, space_;
    std::deque<Item> queue_;
    bool closed_ = false;
    std::exception_ptr error_;
    double write_s_ = 0, encode_s_ = 0;
};

}  // namespace

CharacterPoseFn MannequinPose(const Mannequin& mannequin, const mocap::JointPositions& joints) {
    return
        [&mannequin, &joints](int frame, const std::optional<Rgb>& behaviour, DynamicShapes& out) {
            mannequin.Pose(joints.Frame(frame), behaviour, out);
        };
}

namespace {

// min, mean and per frame of one measure of the character's view, over the frames where it
// shows at all.
nlohmann::json ViewJson(const std::vector<int>& frames, const std::vector<CharacterView>& views,
                        double CharacterView::*measure) {
    nlohmann::json per_frame = nlohmann::json::array();
    double lo = 1, sum = 0;
    int n = 0;
    for (size_t i = 0; i < views.size(); ++i) {
        if (views[i].silhouette_rays == 0) continue;
        const double v = views[i].*measure;
        per_frame.push_back({frames[i], v});
        lo = std::min(lo, v), sum += v, ++n;
    }
    return {{"min", n ? lo : 0.0}, {"mean", n ? sum / n : 0.0}, {"per_frame", per_frame}};
}

}  // namespace

nlohmann::json SequenceReport::ToJson() const {
    const double n = std::max(1, frames);
    return {
        {"frames", frames},
        {"static_build_s", static_build_s},
        {"update_ms_per_frame", 1e3 * update_s / n},
        {"update_max_ms", 1e3 * update_max_s},
        {"render_ms_per_frame", 1e3 * render_s / n},
        {"write_ms_per_frame", 1e3 * write_s / n},
        {"encode_ms_per_frame", 1e3 * encode_s / n},
        {"wall_s", wall_s},
        {"rays", rays.rays()},
        {"mrays_per_s", rays.seconds > 0 ? 1e-6 * rays.rays_per_second() : 0.0},
        {"render_mode", render_mode},
        {"render_mode_note", render_mode_note},
        {"cache_texels", cache_texels},
        {"split_ms_per_frame",
         {{"primary", 1e3 * rays.primary_s / n},
          {"shadow", 1e3 * rays.shadow_s / n},
          {"sky", 1e3 * rays.sky_s / n},
          {"character", 1e3 * rays.character_s / n},
          {"cache_build", 1e3 * rays.cache_build_s / n},
          {"denoise", 1e3 * rays.denoise_s / n}}},
        {"cache_build_s", rays.cache_build_s},
        {"character_visible_fraction",
         ViewJson(view_frames, views, &CharacterView::visible_fraction)},
        {"character_screen_height", ViewJson(view_frames, views, &CharacterView::screen_height)},
        {"cutaway_frames", cutaway_frames},
        {"embree_isa", embree_isa},
        {"body", body},
        {"video", video.filename().string()},
        {"webm", webm.filename().string()},
        {"preview", preview.filename().string()},
        {"strobe", strobe.filename().string()},
        {"contact_sheets", [&] {
             nlohmann::json a = nlohmann::json::array();
             for (const auto& c : contact_sheets) a.push_back(c.generic_string());
             return a;
         }()}};
}

namespace {

// The framing with the motion's root trajectory, unless it has one (follow and demo cameras).
Framing WithTrajectory(Framing framing, const CharacterMotion& motion) {
    if (framing.trajectory.empty()) {
        for (int f = 0; f < motion.joints->num_frames(); ++f)
            framing.trajectory.push_back(motion.joints->At(f, 0).cast<float>());
        framing.fps = static_cast<float>(motion.fps);
    }
    return framing;
}

// A cache of more than StaticLightingCache::kMaxTexels (a scene of thousands of obstacles) costs
// more than it saves: then every ray is traced against everything. Says why, or "".
std::string CacheOrFull(const RenderWorld& world, RenderSettings& s, std::size_t& texels) {
    if (s.mode != RenderMode::kCached) return "";
    texels = StaticLightingCache::CountTexels(world, s);
    if (texels <= StaticLightingCache::kMaxTexels) return "";
    s.mode = RenderMode::kFull;
    return fmt::format("full, not cached: the static lighting cache would need {} texels, over {}",
                       texels, StaticLightingCache::kMaxTexels);
}

}  // namespace

namespace {

// What every frame of one sequence shares.
struct SequenceRun {
    RenderWorld& world;
    const CharacterMotion& motion;
    const SequenceSettings& settings;
    Framing framing;
    float aspect = 1;
    RenderSettings image;
};

// How much of the character the viewer sees, with the obstacles cut away where the mode asks
// (then set in `settings`). At half resolution: a silhouette's share is steady to a percent.
CharacterView ViewWithCutaway(const SequenceRun& run, const Camera& camera,
                              RenderSettings& settings) {
    const int columns = std::max(1, settings.width / 2), rows = std::max(1, settings.height / 2);
    const CharacterView whole = MeasureCharacterView(run.world, camera, columns, rows);
    const CutawayMode mode = run.settings.cutaway.value_or(
        run.settings.camera == CameraKind::kDemo ? CutawayMode::kAuto : CutawayMode::kOff);
    const bool hidden = whole.silhouette_rays > 0 && whole.visible_fraction < kCutawayBelowVisible;
    if (mode == CutawayMode::kOff || (mode == CutawayMode::kAuto && !hidden)) return whole;
    settings.cutaway = Cutaway::Around(run.world.dynamic_bounds(), camera);
    // A fixed camera's copied pixels are those of the whole obstacles.
    settings.fixed_camera = false;
    return MeasureCharacterView(run.world, camera, columns, rows, settings.cutaway);
}

// The overlays asked for, and the characters' names with the name overlay.
void Annotate(const SequenceRun& run, const Camera& camera, int f, Image& image) {
    const FrameAnnotations& a = run.settings.annotations;
    if (a.Any()) AnnotateFrame(image, a, f, run.motion.frame_labels);
    if (a.name && run.motion.tags) TagFrame(image, camera, run.motion.tags(f));
}

// One frame: the character posed, its view measured, the image rendered and handed on.
void RenderOneFrame(const SequenceRun& run, int f, FrameWriter& writer, SequenceReport& report) {
    DynamicShapes shapes;
    PoseAt(run.motion, run.settings, f, shapes);
    if (run.motion.overlays) run.motion.overlays(f, shapes);
    const double update = run.world.SetDynamic(shapes);
    report.update_s += update;
    report.update_max_s = std::max(report.update_max_s, update);
    const Camera camera = FrameCamera(run.settings.camera, run.framing, run.aspect, f);
    RenderSettings settings = run.image;
    report.views.push_back(ViewWithCutaway(run, camera, settings));
    report.view_frames.push_back(f);
    report.cutaway_frames += settings.cutaway.on ? 1 : 0;
    RenderStats stats;
    Image standard_error;
    Image image = RenderFrame(run.world, camera, settings, f, &stats,
                              run.settings.variance ? &standard_error : nullptr);
    report.render_s += stats.seconds;
    report.rays.Add(stats);
    ++report.frames;
    Annotate(run, camera, f, image);
    writer.Push(f, std::move(image), std::move(standard_error));
}

// The strobe: `k` poses evenly over [first, last] in one picture.
void RenderStrobe(const SequenceRun& run, int first, int last, const std::filesystem::path& dir,
                  SequenceReport& report) {
    DynamicShapes shapes;
    const int k = std::max(1, run.settings.strobe);
    for (int i = 0; i < k; ++i) {
        const int f = k == 1 ? first : first + (last - first) * i / (k - 1);
        PoseAt(run.motion, run.settings, f, shapes);
    }
    run.world.SetDynamic(shapes);
    // A strobe shows the whole path, so a following camera becomes the side view (the demo
    // camera the three-quarter one).
    const CameraKind camera = run.settings.camera;
    const CameraKind kind = camera == CameraKind::kFollow ? CameraKind::kSide
                            : camera == CameraKind::kDemo ? CameraKind::kThreeQuarter
                                                          : camera;
    const Image image =
        RenderFrame(run.world, FrameCamera(kind, run.framing, run.aspect, 0), run.image, 0);
    report.strobe = dir / "strobe.png";
    WriteImage(report.strobe, image);
}

}  // namespace

SequenceReport RenderSequence(RenderWorld& world, const CharacterMotion& motion,
                              const SequenceSettings& settings, const std::filesystem::path& dir,
                              const ProgressFn& progress) {
    if (!motion.pose || !motion.joints || motion.joints->num_frames() == 0)
        throw core::InternalError("RenderSequence: no motion to render");
    const core::Stopwatch wall;
    SequenceReport report;
    report.static_build_s = world.static_build_s();
    const int n = motion.joints->num_frames();
    const int first = std::clamp(settings.first, 0, n - 1);
    const int last = settings.last < 0 ? n - 1 : std::clamp(settings.last, first, n - 1);
    SequenceRun run{
        world,
        motion,
        settings,
        WithTrajectory(settings.framing, motion),
        static_cast<float>(settings.image.width) / static_cast<float>(settings.image.height),
        settings.image};
    const int step = std::max(1, settings.step);
    const int total = (settings.write_frames || settings.video ? (last - first) / step + 1 : 0) +
                      (settings.strobe > 0 ? 1 : 0);
    int done = 0;
    run.image.fixed_camera = IsFixedCamera(settings.camera);
    report.render_mode_note = CacheOrFull(world, run.image, report.cache_texels);
    report.render_mode = std::string(RenderModeName(run.image.mode));
    if (settings.write_frames || settings.video) {
        FrameWriter writer(settings, dir);
        for (int f = first; f <= last; f += step) {
            core::ThrowIfInterrupted();
            RenderOneFrame(run, f, writer, report);
            if (progress) progress(++done, total);
        }
        writer.Finish(report);
    }
    if (settings.strobe > 0) {
        core::ThrowIfInterrupted();
        RenderStrobe(run, first, last, dir, report);
        if (progress) progress(++done, total);
    }
    report.wall_s = wall.Elapsed();
    return report;
}

void RenderContactSheet(RenderWorld& world, const CharacterMotion& motion,
                        const SequenceSettings& settings, int centre,
                        const std::filesystem::path& png) {
    const int tile_width = std::max(64, settings.image.width / 4);
    constexpr int kColumns = 8;
    const int n = motion.joints->num_frames();
    RenderSettings tile = settings.image;
    std::size_t texels = 0;
    CacheOrFull(world, tile, texels);
    tile.width = tile_width;
    tile.height = tile_width * 9 / 16;
    const Framing framing = WithTrajectory(settings.framing, motion);
    const float aspect = static_cast<float>(tile.width) / static_cast<float>(tile.height);
    Image sheet(kColumns * tile.width, 2 * tile.height);
    for (int i = 0; i < kColumns; ++i) {
        core::ThrowIfInterrupted();
        const int f = std::clamp(centre + static_cast<int>(std::lround((i - 3) * 0.2 * motion.fps)),
                                 0, n - 1);
        DynamicShapes shapes;
        PoseAt(motion, settings, f, shapes);
        if (motion.overlays) motion.overlays(f, shapes);
        world.SetDynamic(shapes);
        int row = 0;
        for (CameraKind kind : {CameraKind::kFollow, CameraKind::kDemo}) {
            const Image image = RenderFrame(world, FrameCamera(kind, framing, aspect, f), tile, f);
            for (int y = 0; y < tile.height; ++y) {
                std::copy(image.Pixel(0, y), image.Pixel(0, y) + 3 * tile.width,
                          sheet.Pixel(i * tile.width, row * tile.height + y));
            }
            ++row;
        }
    }
    WriteImage(png, sheet);
}

}  // namespace mocapnav::render
