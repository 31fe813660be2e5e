#include "synthesis/passes/transitions.h"

#include <algorithm>
#include <cmath>

#include "anim/rotation_vector.h"

namespace mocapnav::synthesis {
namespace {

// Quintic decay of an offset x0 with rate v0 to zero (value, rate and acceleration) at u = 1.
double DecayShape(double u) {
    return 1 - 10 * u * u * u + 15 * u * u * u * u - 6 * u * u * u * u * u;
}
double DecayRate(double u) { return u - 6 * u * u * u + 8 * u * u * u * u - 3 * u * u * u * u * u; }

void Inertialize(std::vector<SynthFrame>& frames, int b, int n, double fps) {
    const int size = static_cast<int>(frames.size());
    if (b < 2 || b + 1 >= size) return;
    const Pose& prev = frames[static_cast<size_t>(b - 1)].pose;
    const Pose& prev2 = frames[static_cast<size_t>(b - 2)].pose;
    const Pose cur = frames[static_cast<size_t>(b)].pose;
    const Pose cur2 = frames[static_cast<size_t>(b + 1)].pose;
    const double T = n / fps;
    const size_t joints = cur.rotations.size();
    std::vector<Eigen::Vector3d> x0(joints), v0(joints);
    constexpr double kMaxRate =
        10.0;  // rad/s: a bigger velocity mismatch is a pose switch, not motion
    for (size_t j = 0; j < joints; ++j) {
        // The old motion extrapolated one frame onto the switch, minus the new one there.
        const Eigen::Quaterniond step = prev.rotations[j] * prev2.rotations[j].inverse();
        x0[j] = Log(step * prev.rotations[j] * cur.rotations[j].inverse());
        const Eigen::Vector3d w_prev = Log(step) * fps;
        const Eigen::Vector3d w_cur = Log(cur2.rotations[j] * cur.rotations[j].inverse()) * fps;
        v0[j] = w_prev - w_cur;
        if (v0[j].norm() > kMaxRate) v0[j] *= kMaxRate / v0[j].norm();
    }
    // Root height rates from the smaller of two consecutive differences on each side: a gait
    // cycle's wrap can step the pelvis a centimetre in one frame, and that step, carried
    // through the switch as a velocity, would dip the whole body for the blend's length.
    auto y = [&](int f) {
        return frames[static_cast<size_t>(std::clamp(f, 0, size - 1))].pose.root_position.y();
    };
    auto calm = [](double d1, double d2) { return std::abs(d1) < std::abs(d2) ? d1 : d2; };
    const double rate_prev = calm(y(b - 1) - y(b - 2), y(b - 2) - y(b - 3));
    const double rate_cur = calm(y(b + 1) - y(b), y(b + 2) - y(b + 1));
    const double h0 = y(b - 1) + rate_prev - y(b);
    const double hv0 = (rate_prev - rate_cur) * fps;
    for (int k = 0; k < n && b + k < size; ++k) {
        const double u = static_cast<double>(k) / n;
        Pose& p = frames[static_cast<size_t>(b + k)].pose;
        for (size_t j = 0; j < joints; ++j)
            p.rotations[j] = Exp(x0[j] * DecayShape(u) + v0[j] * T * DecayRate(u)) * p.rotations[j];
        p.root_position.y() += h0 * DecayShape(u) + hv0 * T * DecayRate(u);
    }
}

// The root's ground velocity is carried across the switch too: a piece can start slower than
// the one before ended (a standing jump after a walk), and taking the speed away in one frame
// steps the pelvis by the difference. The faster side takes the offset, so the pelvis never
// overshoots into the slower piece (into the obstacle a jump starts in front of): the piece
// before slows into a slower one, the piece after speeds up out of one.
void InertializeGroundVelocity(std::vector<SynthFrame>& frames, int b, int n, double fps) {
    const int size = static_cast<int>(frames.size());
    if (b < 2 || b + 1 >= size) return;
    auto ground = [&](int f) {
        Eigen::Vector3d p = frames[static_cast<size_t>(f)].pose.root_position;
        p.y() = 0;
        return p;
    };
    const Eigen::Vector3d v_prev = ground(b - 1) - ground(b - 2);
    const Eigen::Vector3d v_cur = ground(b + 1) - ground(b);
    const Eigen::Vector3d v0 = (v_prev - v_cur) * fps;
    const double T = n / fps;
    const bool slowing = v_cur.norm() < v_prev.norm();
    // Old motion extrapolated onto the switch minus the new one (after), or the new motion
    // extrapolated back onto the last old frame minus the old one (before).
    const Eigen::Vector3d x0 = slowing ? Eigen::Vector3d(ground(b) - v_cur - ground(b - 1))
                                       : Eigen::Vector3d(ground(b - 1) + v_prev - ground(b));
    for (int k = 0; k < n; ++k) {
        const int f = slowing ? b - 1 - k : b + k;
        if (f < 0 || f >= size) break;
        const double u = static_cast<double>(k) / n;
        frames[static_cast<size_t>(f)].pose.root_position +=
            x0 * DecayShape(u) + v0 * T * DecayRate(u);
    }
}

void Crossfade(std::vector<SynthFrame>& frames, int b, int n) {
    if (b < 1) return;
    const Pose held = frames[static_cast<size_t>(b - 1)].pose;
    for (int k = 0; k < n && b + k < static_cast<int>(frames.size()); ++k) {
        const double u = static_cast<double>(k + 1) / (n + 1);
        const double s = u * u * (3 - 2 * u);
        Pose& p = frames[static_cast<size_t>(b + k)].pose;
        const Eigen::Vector3d root = p.root_position;
        p = Interpolate(held, p, s);
        p.root_position.x() = root.x();
        p.root_position.z() = root.z();
    }
}

}  // namespace

std::string_view TransitionModeName(TransitionMode mode) {
    switch (mode) {
        case TransitionMode::kCut:
            return "cut";
        case TransitionMode::kCrossfade:
            return "crossfade";
        case TransitionMode::kInertialization:
            return "inertialization";
    }
    return "?";
}

bool ParseTransitionMode(std::string_view name, TransitionMode& mode) {
    for (TransitionMode m :
         {TransitionMode::kCut, TransitionMode::kCrossfade, TransitionMode::kInertialization}) {
        if (TransitionModeName(m) == name) {
            mode = m;
            return true;
        }
    }
    return false;
}

void ApplyTransitions(std::vector<SynthFrame>& frames, const std::vector<int>& boundaries,
                      TransitionMode mode, double blend_s, double fps,
                      const std::vector<int>& on_path) {
    const int n = std::max(1, static_cast<int>(std::lround(blend_s * fps)));
    for (int b : boundaries) {
        if (mode == TransitionMode::kInertialization) {
            Inertialize(frames, b, n, fps);
            // Over twice the blend: stopping from a walk takes longer than turning a joint.
            if (std::find(on_path.begin(), on_path.end(), b) == on_path.end())
                InertializeGroundVelocity(frames, b, 2 * n, fps);
        }
        if (mode == TransitionMode::kCrossfade) Crossfade(frames, b, n);
    }
}

void SmoothCorrectionsAtBoundaries(const std::vector<Pose>& before, std::vector<SynthFrame>& frames,
                                   const std::vector<int>& boundaries, int window) {
    const int n = static_cast<int>(frames.size());
    if (before.size() != frames.size() || window < 1) return;
    // How much of the smoothed correction each frame takes: 1 at the switch, easing to 0
    // `window` frames away (the nearest boundary's).
    std::vector<double> weight(static_cast<size_t>(n), 0.0);
    for (int b : boundaries) {
        for (int f = std::max(0, b - window); f < std::min(n, b + window); ++f) {
            const double u = std::clamp(1 - std::abs(f - (b - 0.5)) / (window + 0.5), 0.0,
                                        1.0);  // b - 0.5: the switch
            weight[static_cast<size_t>(f)] =
                std::max(weight[static_cast<size_t>(f)], u * u * (3 - 2 * u));
        }
    }
    // Each joint's correction as a rotation vector, from the unmodified frames.
    const auto correction = [&](int f, size_t j) {
        return Log(before[static_cast<size_t>(f)].rotations[j].inverse() *
                   frames[static_cast<size_t>(f)].pose.rotations[j]);
    };
    constexpr int kRadius = 3;
    constexpr double kSigma = 1.5;
    std::vector<std::vector<Eigen::Quaterniond>> out(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        const double w = weight[static_cast<size_t>(f)];
        if (w <= 0) continue;
        const size_t joints = frames[static_cast<size_t>(f)].pose.rotations.size();
        out[static_cast<size_t>(f)].resize(joints);
        for (size_t j = 0; j < joints; ++j) {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            double g_sum = 0;
            for (int k = std::max(0, f - kRadius); k <= std::min(n - 1, f + kRadius); ++k) {
                const double g = std::exp(-(k - f) * (k - f) / (2 * kSigma * kSigma));
                sum += g * correction(k, j);
                g_sum += g;
            }
            const Eigen::Vector3d own = correction(f, j);
            out[static_cast<size_t>(f)][j] =
                before[static_cast<size_t>(f)].rotations[j] * Exp(own + w * (sum / g_sum - own));
        }
    }
    for (int f = 0; f < n; ++f)
        if (!out[static_cast<size_t>(f)].empty())
            frames[static_cast<size_t>(f)].pose.rotations = std::move(out[static_cast<size_t>(f)]);
}

double LargestAngularSpeedJump(const std::vector<SynthFrame>& frames,
                               const std::vector<int>& boundaries, double fps) {
    double worst = 0;
    for (int b : boundaries) {
        if (b < 2 || b >= static_cast<int>(frames.size())) continue;
        const Pose& a = frames[static_cast<size_t>(b - 2)].pose;
        const Pose& p = frames[static_cast<size_t>(b - 1)].pose;
        const Pose& c = frames[static_cast<size_t>(b)].pose;
        for (size_t j = 0; j < c.rotations.size(); ++j) {
            const Eigen::Vector3d before = Log(p.rotations[j] * a.rotations[j].inverse()) * fps;
            const Eigen::Vector3d across = Log(c.rotations[j] * p.rotations[j].inverse()) * fps;
            worst = std::max(worst, (across - before).norm());
        }
    }
    return worst;
}

}  // namespace mocapnav::synthesis
