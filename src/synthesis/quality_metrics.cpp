#include "synthesis/quality_metrics.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "anim/body_capsules.h"
#include "core/error.h"
#include "synthesis/frames/path_frame.h"
#include "synthesis/passes/obstacle_distance.h"
#include "synthesis/passes/pelvis_smoothing.h"
#include "synthesis/passes/transitions.h"

namespace mocapnav::synthesis {
namespace {

// The distance from a point to the path's polyline, exact, in time that grows with the path's
// chunks near the point rather than its length: each chunk of segments has a bounding box, and
// a chunk no nearer than the best segment found yet is passed over.
class PolylineDistance {
  public:
    explicit PolylineDistance(const std::vector<planner::PathSample>& path) : path_(path) {
        for (size_t i = 0; i + 1 < path.size(); i += kChunk) {
            Eigen::AlignedBox2d box;
            for (size_t j = i; j <= std::min(i + kChunk, path.size() - 1); ++j)
                box.extend(path[j].position);
            boxes_.push_back(box);
        }
    }
    // `near` is a sample the point is likely close to: its chunk is measured first.
    double operator()(const Eigen::Vector2d& p, size_t near) const {
        if (path_.size() == 1) return (p - path_[0].position).norm();
        double best = 1e300;
        const size_t first = std::min(near / kChunk, boxes_.size() - 1);
        Chunk(p, first, best);
        for (size_t c = 0; c < boxes_.size(); ++c)
            if (c != first && boxes_[c].exteriorDistance(p) < best) Chunk(p, c, best);
        return best;
    }

  private:
    static constexpr size_t kChunk = 32;
    void Chunk(const Eigen::Vector2d& p, size_t c, double& best) const {
        for (size_t i = c * kChunk; i < std::min((c + 1) * kChunk, path_.size() - 1); ++i) {
            const Eigen::Vector2d a = path_[i].position, d = path_[i + 1].position - a;
            const double t =
                d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
            best = std::min(best, (p - (a + t * d)).norm());
        }
    }
    const std::vector<planner::PathSample>& path_;
    std::vector<Eigen::AlignedBox2d> boxes_;
};

}  // namespace

namespace {

// One point's skating (Zhang et al. 2018): the mean over frame pairs of its horizontal speed
// while within H of its planted height (its 5th-percentile height), weighted by
// 2 - 2^(h / H). `height` in metres, `ground` its horizontal position in metres; `frame`
// (if given) each entry's frame number: only pairs of successive frames are counted (a crawl's
// frames with a squat left out between them moved the hands 0.7 m in one "frame").
struct Slide {
    double planted_m = 0, mps = 0;
};
Slide WeightedSlide(const std::vector<double>& height, const std::vector<Eigen::Vector2d>& ground,
                    double fps, const std::vector<int>* frame = nullptr) {
    constexpr double kH = 0.025;
    const size_t n = height.size();
    if (n < 2) return {};
    std::vector<double> sorted = height;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(n / 20), sorted.end());
    Slide out{sorted[n / 20], 0};
    size_t pairs = 0;
    for (size_t f = 1; f < n; ++f) {
        if (frame && (*frame)[f] != (*frame)[f - 1] + 1) continue;
        ++pairs;
        const double h = height[f] - out.planted_m;
        if (h >= kH) continue;
        out.mps +=
            (ground[f] - ground[f - 1]).norm() * fps * (2 - std::pow(2.0, std::max(0.0, h) / kH));
    }
    out.mps /= static_cast<double>(std::max<size_t>(1, pairs));
    return out;
}

}  // namespace

double FootSkating(const CharacterRig& rig, const std::vector<SynthFrame>& frames, double fps) {
    const size_t n = frames.size();
    if (n < 2) return 0;
    const std::array<int, 4> joints = {rig.ankle[0], rig.ankle[1], rig.toe[0], rig.toe[1]};
    std::vector<Eigen::Matrix3Xd> p(n);
    for (size_t f = 0; f < n; ++f) PoseJointPositions(*rig.skeleton, frames[f].pose, p[f]);
    double total = 0;
    std::vector<double> h(n);
    std::vector<Eigen::Vector2d> ground(n);
    for (int j : joints) {
        for (size_t f = 0; f < n; ++f) {
            h[f] = p[f](1, j) * rig.unit_to_m;
            ground[f] = Eigen::Vector2d(p[f](0, j), p[f](2, j)) * rig.unit_to_m;  // file x, z
        }
        total += WeightedSlide(h, ground, fps).mps;
    }
    return total / static_cast<double>(joints.size());
}

std::vector<double> FrameClearances(const CharacterRig& rig, const std::vector<SynthFrame>& frames,
                                    const scene::Scene& scene, double reach_m) {
    std::vector<double> out;
    out.reserve(frames.size());
    const std::vector<BodyCapsule> capsules = BodyCapsules(rig);
    double widest = 0;
    for (const BodyCapsule& c : capsules) widest = std::max(widest, c.radius_m);
    // Only obstacles near the body can come within the reach: a scene of thousands has a few.
    const ObstacleIndex index(scene);
    Eigen::Matrix3Xd p, q;
    for (const SynthFrame& frame : frames) {
        core::ThrowIfInterrupted();
        PoseJointPositions(*rig.skeleton, frame.pose, p);
        q.resize(3, p.cols());
        for (Eigen::Index j = 0; j < p.cols(); ++j) q.col(j) = ScenePoint(rig, p.col(j));
        const std::vector<const scene::Obstacle*> near =
            index.Near(q.rowwise().minCoeff(), q.rowwise().maxCoeff(), widest + reach_m);
        double closest = reach_m;
        for (const BodyCapsule& c : capsules) {
            if (near.empty()) break;
            const Eigen::Vector3d a = q.col(c.from), b = q.col(c.to);
            const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.02)));
            for (int k = 0; k <= steps; ++k) {
                const Eigen::Vector3d x = a + (b - a) * (static_cast<double>(k) / steps);
                for (const scene::Obstacle* o : near) {
                    closest =
                        std::min(closest, index.Distance(*o, x, c.radius_m + reach_m) - c.radius_m);
                }
            }
        }
        out.push_back(closest);
    }
    return out;
}

namespace {

constexpr double kSupportOnFloorM = 0.03;
// Squatting with the pelvis low puts the head further above it than crawling or lying does.
constexpr double kCrawlingHeadOverPelvisM = 0.2;

// A support point: a joint and its capsule radius (metres).
using SupportPoint = std::pair<int, double>;

// The crawling frames' joints (scene metres), with their frame numbers: the pelvis below
// kCrawlingPelvisM and the head less than kCrawlingHeadOverPelvisM above it.
struct CrawlingFrames {
    std::vector<Eigen::Matrix3Xd> p;
    std::vector<int> frame;
    // The height of a support point's capsule surface in crawling frame f.
    double Surface(size_t f, const SupportPoint& j) const { return p[f](2, j.first) - j.second; }
};

CrawlingFrames FindCrawlingFrames(const CharacterRig& rig, const std::vector<SynthFrame>& frames,
                                  int first, int last) {
    CrawlingFrames c;
    Eigen::Matrix3Xd q;
    for (int f = std::max(0, first); f <= last && f < static_cast<int>(frames.size()); ++f) {
        PoseJointPositions(*rig.skeleton, frames[static_cast<size_t>(f)].pose, q);
        if (q(1, 0) * rig.unit_to_m > kCrawlingPelvisM) continue;  // crouched or standing
        if ((q(1, rig.parts[mocap::BodyPart::kHead]) - q(1, 0)) * rig.unit_to_m >
            kCrawlingHeadOverPelvisM)
            continue;  // squatting
        Eigen::Matrix3Xd m(3, q.cols());
        for (Eigen::Index j = 0; j < q.cols(); ++j) m.col(j) = ScenePoint(rig, q.col(j));
        c.p.push_back(std::move(m));
        c.frame.push_back(f);
    }
    return c;
}

// Sliding as foot skating is measured (FootSkating), over the points that rest on the floor at
// all (their 5th-percentile surface height within kSupportOnFloorM of it): their mean, and the
// worst of them in `worst` (an elbow may slide while the hand holds).
double MeanSlide(const CrawlingFrames& c, const std::vector<SupportPoint>& points, double fps,
                 double& worst) {
    double total = 0;
    int used = 0;
    std::vector<double> h(c.p.size());
    std::vector<Eigen::Vector2d> ground(c.p.size());
    for (const auto& j : points) {
        for (size_t f = 0; f < c.p.size(); ++f) {
            h[f] = c.Surface(f, j);
            ground[f] = c.p[f].col(j.first).head<2>();
        }
        const Slide sl = WeightedSlide(h, ground, fps, &c.frame);
        if (c.p.size() < 2 || sl.planted_m > kSupportOnFloorM) continue;
        total += sl.mps;
        worst = std::max(worst, sl.mps);
        ++used;
    }
    return used > 0 ? total / used : 0.0;
}

// The fastest an arm joint moves about the pelvis from one crawling frame to the next: an arm
// that jumps in a frame shows here.
double FastestArm(const CrawlingFrames& c, const std::vector<SupportPoint>& arms, double fps) {
    double fastest = 0;
    for (size_t f = 1; f < c.p.size(); ++f) {
        if (c.frame[f] != c.frame[f - 1] + 1) continue;
        for (const auto& j : arms) {
            const Eigen::Vector3d d = (c.p[f].col(j.first) - c.p[f].col(0)) -
                                      (c.p[f - 1].col(j.first) - c.p[f - 1].col(0));
            fastest = std::max(fastest, d.norm() * fps);
        }
    }
    return fastest;
}

}  // namespace

CrawlSupport MeasureCrawlSupport(const CharacterRig& rig, const std::vector<SynthFrame>& frames,
                                 int first, int last, double fps) {
    CrawlSupport out;
    constexpr double kUnderFloor = kPenetrationToleranceM;  // as an obstacle's penetration counts
    // Support points: the knees, and the joints of the arms (the upper body's bones of arm
    // radius, not the trunk, neck or head).
    std::vector<SupportPoint> knees, arms;
    for (int side = 0; side < 2; ++side)
        knees.push_back({rig.knee[static_cast<size_t>(side)], 0.055});
    for (const BodyCapsule& c : BodyCapsules(rig)) {
        const bool upper =
            std::find(rig.upper_body.begin(), rig.upper_body.end(), c.to) != rig.upper_body.end();
        if (upper && c.radius_m < 0.05) arms.push_back({c.to, c.radius_m});
    }
    const CrawlingFrames c = FindCrawlingFrames(rig, frames, first, last);
    out.frames = static_cast<int>(c.p.size());
    auto any_down = [&](size_t f, const std::vector<SupportPoint>& points) {
        return std::any_of(points.begin(), points.end(), [&](const auto& j) {
            return std::abs(c.Surface(f, j)) <= kSupportOnFloorM;
        });
    };
    for (size_t f = 0; f < c.p.size(); ++f) {
        out.knees_on_floor += any_down(f, knees) ? 1 : 0;
        out.arms_on_floor += any_down(f, arms) ? 1 : 0;
        double lowest = 1e300;
        for (const auto* points : {&knees, &arms})
            for (const auto& j : *points) lowest = std::min(lowest, c.Surface(f, j));
        out.under_floor_max_m = std::max(out.under_floor_max_m, -lowest);
        out.under_floor_frames += -lowest > kUnderFloor ? 1 : 0;
    }
    out.knee_slide_mps = MeanSlide(c, knees, fps, out.knee_slide_max_mps);
    out.arm_slide_mps = MeanSlide(c, arms, fps, out.arm_slide_max_mps);
    out.arm_speed_max_mps = FastestArm(c, arms, fps);
    return out;
}

QualityMetrics MeasureQuality(const CharacterRig& rig, const std::vector<SynthFrame>& frames,
                              double fps, const std::vector<planner::PathSample>& path,
                              const scene::Scene& scene, const std::vector<int>& boundaries) {
    QualityMetrics q;
    double sum = 0;
    const PolylineDistance to_path(path);
    for (size_t i = 0; i < frames.size() && !path.empty(); ++i) {
        const Eigen::Vector3d root = ScenePoint(rig, frames[i].pose.root_position);
        // Frames and path samples share the frame rate: frame i is near sample i.
        const double d = to_path(root.head<2>(), i);
        sum += d;
        q.root_deviation_max_m = std::max(q.root_deviation_max_m, d);
    }
    q.root_deviation_mean_m = frames.empty() ? 0 : sum / static_cast<double>(frames.size());
    q.foot_skating_mps = FootSkating(rig, frames, fps);
    q.frame_clearance_m = FrameClearances(rig, frames, scene, kClearanceReachM);
    for (size_t i = 0; i < q.frame_clearance_m.size(); ++i) {
        const double depth = -q.frame_clearance_m[i];
        const int f = static_cast<int>(i);
        if (depth > q.penetration_max_m) {
            q.penetration_max_m = depth;
            q.penetration_max_frame = f;
        }
        if (depth <= kPenetrationToleranceM) continue;
        ++q.penetrating_frames;
        if (q.penetrating_runs.empty() || q.penetrating_runs.back()[1] != f - 1)
            q.penetrating_runs.push_back({f, f});
        else
            q.penetrating_runs.back()[1] = f;
    }
    q.transition_speed_jump_rps = LargestAngularSpeedJump(frames, boundaries, fps);
    const PelvisStepResult step = PelvisStep(rig, frames);
    q.pelvis_step_max_m = step.max_m;
    q.pelvis_step_frame = step.frame;
    return q;
}

nlohmann::json CrawlSupport::ToJson() const {
    return {{"crawling_frames", frames},
            {"knees_on_floor_frames", knees_on_floor},
            {"forearms_or_hands_on_floor_frames", arms_on_floor},
            {"knee_slide_mps", knee_slide_mps},
            {"forearm_or_hand_slide_mps", arm_slide_mps},
            {"knee_slide_max_mps", knee_slide_max_mps},
            {"forearm_or_hand_slide_max_mps", arm_slide_max_mps},
            {"arm_speed_max_mps", arm_speed_max_mps},
            {"under_floor_max_m", under_floor_max_m},
            {"under_floor_frames", under_floor_frames}};
}

nlohmann::json QualityMetrics::ToJson() const {
    return {{"root_deviation_mean_m", root_deviation_mean_m},
            {"root_deviation_max_m", root_deviation_max_m},
            {"foot_skating_mps", foot_skating_mps},
            {"penetrating_frames", penetrating_frames},
            {"penetration_max_m", penetration_max_m},
            {"penetration_max_frame", penetration_max_frame},
            {"penetrating_frame_runs", penetrating_runs},
            {"transition_speed_jump_rad_per_s", transition_speed_jump_rps},
            {"pelvis_step_max_m", pelvis_step_max_m},
            {"pelvis_step_frame", pelvis_step_frame}};
}

}  // namespace mocapnav::synthesis
