#include "mocap/clip_stats.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace mocapnav::mocap {
namespace {

double Median(std::vector<double> v) {
    if (v.empty()) return 0;
    const size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(mid), v.end());
    return v[mid];
}

}  // namespace

std::string ClipStats::ToString() const {
    return fmt::format("ClipStats(dialect {}, stature {:.3f} m, speed {:.2f} m/s, turn {:.0f} deg)",
                       dialect, stature_m, mean_ground_speed_mps, net_turn_deg);
}

double FloorHeight(const JointPositions& positions, const Skeleton& skeleton,
                   const BodyPartMap& parts) {
    std::vector<int> feet = {parts[BodyPart::kLeftFoot], parts[BodyPart::kRightFoot],
                             parts[BodyPart::kLeftToe], parts[BodyPart::kRightToe]};
    for (int toe : {parts[BodyPart::kLeftToe], parts[BodyPart::kRightToe]}) {
        for (int c : skeleton.Children(toe)) {
            if (skeleton.is_end_site(c)) feet.push_back(c);
        }
    }
    double floor = 1e300;
    for (int f = 0; f < positions.num_frames(); ++f) {
        for (int j : feet) floor = std::min(floor, positions.Height(f, j));
    }
    return floor;
}

double HeadTopHeight(const JointPositions& positions, const BodyPartMap& parts, int frame) {
    const int head = parts[BodyPart::kHead];
    if (parts.head_top >= 0 &&
        (positions.At(frame, parts.head_top) - positions.At(frame, head)).norm() >= 0.05) {
        return positions.Height(frame, parts.head_top) + kHeadTopAboveHeadEndM;
    }
    return positions.Height(frame, head) + kHeadTopAboveHeadJointM;
}

Eigen::Vector2d FacingFromHips(const JointPositions& positions, const BodyPartMap& parts,
                               int frame) {
    const Eigen::Vector3d r = positions.At(frame, parts[BodyPart::kRightHip]) -
                              positions.At(frame, parts[BodyPart::kLeftHip]);
    // up x r with up = +Z: (-r.y, r.x).
    Eigen::Vector2d f(-r.y(), r.x());
    const double n = f.norm();
    return n > 1e-9 ? Eigen::Vector2d(f / n) : Eigen::Vector2d(1, 0);
}

std::vector<Eigen::Vector2d> SmoothedGroundTrack(const JointPositions& positions, int pelvis,
                                                 double frame_time_s, double window_s) {
    const int n = positions.num_frames();
    const int half = std::max(0, static_cast<int>(std::lround(0.5 * window_s / frame_time_s)));
    std::vector<Eigen::Vector2d> raw(static_cast<size_t>(n)), out(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) raw[static_cast<size_t>(f)] = positions.At(f, pelvis).head<2>();
    for (int f = 0; f < n; ++f) {
        const int a = std::max(0, f - half), b = std::min(n - 1, f + half);
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        for (int k = a; k <= b; ++k) sum += raw[static_cast<size_t>(k)];
        out[static_cast<size_t>(f)] = sum / (b - a + 1);
    }
    return out;
}

ClipStats ComputeClipStats(const Clip& clip, const JointPositions& positions,
                           const BodyPartMap& parts) {
    const Skeleton& s = *clip.skeleton;
    ClipStats st;
    st.dialect = parts.dialect;
    st.floor_z_m = FloorHeight(positions, s, parts);
    const int n = positions.num_frames();
    double lo = 1e300, hi = -1e300, head_min = 1e300;
    std::vector<double> tops, pelvis;
    for (int f = 0; f < n; ++f) {
        // A dummy root above the pelvis (Bandai's joint_Root stays at the origin) is no body part.
        for (int j = parts[BodyPart::kPelvis] == 0 ? 0 : 1; j < s.num_joints(); ++j) {
            lo = std::min(lo, positions.Height(f, j));
            hi = std::max(hi, positions.Height(f, j));
        }
        tops.push_back(HeadTopHeight(positions, parts, f) - st.floor_z_m);
        pelvis.push_back(positions.Height(f, parts[BodyPart::kPelvis]) - st.floor_z_m);
        head_min = std::min(head_min, positions.Height(f, parts[BodyPart::kHead]) - st.floor_z_m);
    }
    st.min_height_m = lo - st.floor_z_m;
    st.max_height_m = hi - st.floor_z_m;
    st.stature_m = Median(tops);
    st.pelvis_height_median_m = Median(pelvis);
    st.head_min_m = head_min;

    // A gait cycle is about a second; short clips (a 1.2 s run) get a shorter window.
    const double window_s = std::min(1.0, clip.duration_s() / 4);
    const auto track =
        SmoothedGroundTrack(positions, parts[BodyPart::kPelvis], clip.frame_time_s, window_s);
    const int half = static_cast<int>(std::lround(0.5 * window_s / clip.frame_time_s));
    const int first = std::min(half, n - 1), last = std::max(first, n - 1 - half);
    double length = 0;
    for (int f = first + 1; f <= last; ++f) {
        length += (track[static_cast<size_t>(f)] - track[static_cast<size_t>(f - 1)]).norm();
    }
    const double span_s = (last - first) * clip.frame_time_s;
    st.mean_ground_speed_mps = span_s > 0 ? length / span_s : 0;

    double turn = 0;
    Eigen::Vector2d prev = FacingFromHips(positions, parts, 0);
    for (int f = 1; f < n; ++f) {
        const Eigen::Vector2d cur = FacingFromHips(positions, parts, f);
        turn += std::atan2(prev.x() * cur.y() - prev.y() * cur.x(), prev.dot(cur));
        prev = cur;
    }
    st.net_turn_deg = turn * 180.0 / 3.14159265358979323846;
    return st;
}

}  // namespace mocapnav::mocap
