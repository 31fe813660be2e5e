#include "motiondb/motion_example.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "mocap/clip_stats.h"

namespace mocapnav::motiondb {
namespace {

double Median(const Eigen::VectorXd& row) {
    std::vector<double> v(row.data(), row.data() + row.size());
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

// A window of `length` frames around `centre`, shifted to lie inside [0, frames).
ExampleWindow WindowAround(int centre, int length, int frames) {
    ExampleWindow w;
    if (length >= frames) {
        w.last = frames - 1;
    } else {
        w.first = std::clamp(centre - length / 2, 0, frames - length);
        w.last = w.first + length - 1;
    }
    w.peak = centre;
    return w;
}

// Peaks of `signal` above `threshold`, one per run of frames above it, runs closer than
// `gap` frames merged.
std::vector<int> EventPeaks(const Eigen::VectorXd& signal, double threshold, int gap) {
    std::vector<int> peaks;
    int last_end = -gap - 1;
    for (int f = 0; f < signal.size(); ++f) {
        if (signal[f] <= threshold) continue;
        int end = f;
        while (end + 1 < signal.size() && signal[end + 1] > threshold) ++end;
        Eigen::Index best = 0;
        signal.segment(f, end - f + 1).maxCoeff(&best);
        const int peak = f + static_cast<int>(best);
        if (!peaks.empty() && f - last_end <= gap) {
            if (signal[peak] > signal[peaks.back()]) peaks.back() = peak;
        } else {
            peaks.push_back(peak);
        }
        last_end = end;
        f = end;
    }
    return peaks;
}

// Crawling holds the pelvis above this; lying flat (the rests of the ACCAD crawls, pelvis
// 0.10-0.15 m) does not.
constexpr double kCrawlPelvisMinM = 0.16;
// ... and below this: crawling on hands and knees keeps it under 0.45 m (SFU 0007, 0.18-0.41
// m), a crouch's is 0.5-0.6 m and walking's 0.9 m. The SFU crawl walks and turns for its first
// 3 s: without this bound those windows were crawl examples (taken for walks and runs
// leaving that clip out, and CMU 02_06's bends were taken for them).
constexpr double kCrawlPelvisMaxM = 0.5;

// How far the head is below its clip median, 0 where the feet are up (a bend is the head low
// with the feet on the floor; a jump's tuck is not one).
Eigen::VectorXd BendSignal(const Eigen::MatrixXd& heights, const CuttingRule& rule) {
    const auto feet = static_cast<Eigen::Index>(ObservedPoint::kFeet);
    const auto head = static_cast<Eigen::Index>(ObservedPoint::kHead);
    Eigen::VectorXd signal =
        Median(heights.row(head).transpose()) - heights.row(head).transpose().array();
    for (Eigen::Index f = 0; f < signal.size(); ++f) {
        if (heights(feet, f) > rule.bend_feet_max_m) signal[f] = 0;
    }
    return signal;
}

}  // namespace

std::vector<ExampleWindow> CutClip(const Eigen::MatrixXd& heights, double fps,
                                   const std::string& label, const CuttingRule& rule) {
    const int frames = static_cast<int>(heights.cols());
    const int length = std::max(2, static_cast<int>(std::lround(rule.window_s * fps)));
    std::vector<ExampleWindow> out;
    const Behaviour behaviour = BehaviourOf(label);
    if (IsGait(behaviour) || behaviour == Behaviour::kCrawl) {
        // A crawl clip rests lying flat at its ends (or walks before getting down): its windows
        // are those of the crawl, the pelvis off the floor and low throughout.
        // A walk or run window has no bend in it: ACCAD c17 turns round touching the floor
        // (head 1 m down), which is no example of running.
        const auto pelvis = static_cast<Eigen::Index>(ObservedPoint::kPelvis);
        const Eigen::VectorXd bend =
            behaviour == Behaviour::kCrawl ? Eigen::VectorXd() : BendSignal(heights, rule);
        const auto moving = [&](int first) {
            if (behaviour != Behaviour::kCrawl)
                return bend.segment(first, length).maxCoeff() <= rule.bend_head_drop_m;
            const auto window = heights.row(pelvis).segment(first, length);
            return window.minCoeff() > kCrawlPelvisMinM && window.maxCoeff() < kCrawlPelvisMaxM;
        };
        const int step = std::max(1, static_cast<int>(std::lround(rule.locomotion_step_s * fps)));
        for (int start = 0; out.size() < static_cast<size_t>(rule.max_locomotion_windows);
             start += step) {
            if (start + length > frames) {
                if (out.empty() && behaviour != Behaviour::kCrawl)
                    out.push_back({0, frames - 1, -1});
                break;
            }
            if (moving(start)) out.push_back({start, start + length - 1, -1});
        }
        return out;
    }
    if (!IsPeakedEvent(behaviour)) return out;
    const auto feet = static_cast<Eigen::Index>(ObservedPoint::kFeet);
    Eigen::VectorXd signal(frames);
    double threshold = 0;
    if (behaviour == Behaviour::kJump) {
        signal = heights.row(feet).transpose().array() - Median(heights.row(feet).transpose());
        threshold = rule.jump_feet_rise_m;
    } else {
        signal = BendSignal(heights, rule);
        threshold = rule.bend_head_drop_m;
    }
    const int gap = static_cast<int>(std::lround(rule.min_event_gap_s * fps));
    std::vector<int> peaks = EventPeaks(signal, threshold, gap);
    if (peaks.empty()) {
        Eigen::Index best = 0;
        signal.maxCoeff(&best);
        peaks.push_back(static_cast<int>(best));
    }
    for (int p : peaks) out.push_back(WindowAround(p, length, frames));
    return out;
}

ExampleWindow QueryWindow(const Eigen::MatrixXd& heights, double fps, const CuttingRule& rule) {
    const int frames = static_cast<int>(heights.cols());
    const int length = std::max(2, static_cast<int>(std::lround(rule.window_s * fps)));
    if (frames <= length * 5 / 4) return {0, frames - 1, -1};
    return WindowAround(FindCentreFrame(heights, CentreRule::kLargestExcursion), length, frames);
}

ExampleParams ComputeExampleParams(const ClipAnalysis& a, const ExampleWindow& w, double fps) {
    ExampleParams p;
    const int n = w.last - w.first + 1;
    p.duration_s = (n - 1) / fps;
    const auto& pos = a.positions;
    const int pelvis = a.parts[mocap::BodyPart::kPelvis];
    const auto track =
        mocap::SmoothedGroundTrack(pos, pelvis, 1.0 / fps, std::min(1.0, p.duration_s / 2));
    double length = 0;
    for (int f = w.first + 1; f <= w.last; ++f) {
        length += (track[static_cast<size_t>(f)] - track[static_cast<size_t>(f - 1)]).norm();
    }
    p.speed_mps = p.duration_s > 0 ? length / p.duration_s : 0;
    double turn = 0;
    Eigen::Vector2d prev = mocap::FacingFromHips(pos, a.parts, w.first);
    for (int f = w.first + 1; f <= w.last; ++f) {
        const Eigen::Vector2d cur = mocap::FacingFromHips(pos, a.parts, f);
        turn += std::atan2(prev.x() * cur.y() - prev.y() * cur.x(), prev.dot(cur));
        prev = cur;
    }
    p.turn_rate_dps = p.duration_s > 0 ? turn * 180.0 / 3.14159265358979323846 / p.duration_s : 0;
    const Eigen::MatrixXd& h = a.heights;
    const auto feet = static_cast<Eigen::Index>(ObservedPoint::kFeet);
    const auto pelvis_row = static_cast<Eigen::Index>(ObservedPoint::kPelvis);
    const auto head = static_cast<Eigen::Index>(ObservedPoint::kHead);
    p.jump_height_feet_m =
        std::max(0.0, h.row(feet).segment(w.first, n).maxCoeff() - Median(h.row(feet).transpose()));
    p.jump_height_pelvis_m = std::max(0.0, h.row(pelvis_row).segment(w.first, n).maxCoeff() -
                                               Median(h.row(pelvis_row).transpose()));
    p.bend_depth_m =
        std::max(0.0, Median(h.row(head).transpose()) - h.row(head).segment(w.first, n).minCoeff());
    return p;
}

std::string MotionExample::ToString() const {
    return fmt::format(
        "MotionExample({} from {} frames {}-{}, {:.2f} m/s, jump {:.2f} m, bend {:.2f} m)", label,
        clip, window.first, window.last, params.speed_mps, params.jump_height_feet_m,
        params.bend_depth_m);
}

}  // namespace mocapnav::motiondb
