#include "retarget/retargeter.h"

#include <algorithm>
#include <cmath>

#include "anim/two_bone_ik.h"
#include "core/convention.h"
#include "mocap/structural_mapping.h"

namespace mocapnav::retarget {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using mocap::BodyPart;

Matrix3d SceneAxes(int up_axis) {
    return up_axis == 2 ? Matrix3d::Identity() : core::SceneFromYUp();
}

// One skeleton's rest pose in scene metres, and its chains.
struct RestBody {
    const HumanoidSkeleton* h = nullptr;
    BodyChains chains;
    std::vector<Vector3d> p;  // scene metres
    Vector3d P(int j) const { return p[static_cast<size_t>(j)]; }
    int part(BodyPart b) const { return h->parts[b]; }

    RestBody(const HumanoidSkeleton& skeleton, const Matrix3d& axes) : h(&skeleton) {
        chains = FindBodyChains(*h->skeleton, h->parts, axes, h->source);
        for (const Vector3d& r : mocap::RestPositions(*h->skeleton))
            p.push_back(axes * r * h->unit_to_m);
    }
    double LegLength() const {
        double sum = 0;
        for (auto [hip, knee, ankle] :
             {std::tuple{BodyPart::kLeftHip, BodyPart::kLeftKnee, BodyPart::kLeftFoot},
              std::tuple{BodyPart::kRightHip, BodyPart::kRightKnee, BodyPart::kRightFoot}})
            sum += (P(part(knee)) - P(part(hip))).norm() + (P(part(ankle)) - P(part(knee))).norm();
        return 0.5 * sum;
    }
    // The ankle's height above the lowest point of its foot (toe, End Sites), both feet's mean.
    double AnkleHeight() const {
        double sum = 0;
        for (BodyPart ankle : {BodyPart::kLeftFoot, BodyPart::kRightFoot}) {
            const int a = part(ankle);
            double low = P(a).z();
            for (int j = a + 1; j < h->skeleton->num_joints(); ++j) {
                for (int k = j; k >= 0; k = h->skeleton->parent(k)) {
                    if (k == a) {
                        low = std::min(low, P(j).z());
                        break;
                    }
                }
            }
            sum += P(a).z() - low;
        }
        return 0.5 * sum;
    }
    // Arc-length coordinate of each spine joint: 0 at the pelvis, 1 at the chest, 2 at the head.
    std::vector<double> SpineCoordinates() const {
        const auto& sp = chains.spine;
        std::vector<double> u(sp.size(), 0.0), len(sp.size(), 0.0);
        for (size_t i = 1; i < sp.size(); ++i)
            len[i] = len[i - 1] + (P(sp[i]) - P(sp[i - 1])).norm();
        const auto chest = static_cast<size_t>(chains.chest);
        for (size_t i = 0; i < sp.size(); ++i) {
            if (i <= chest)
                u[i] = len[chest] > 0 ? len[i] / len[chest] : 1.0;
            else
                u[i] = 1 + (len[i] - len[chest]) / std::max(1e-12, len.back() - len[chest]);
        }
        return u;
    }
};

// An orthonormal frame whose first axis is `primary` and second lies in its plane with
// `secondary`.
Matrix3d BoneFrame(const Vector3d& primary, const Vector3d& secondary) {
    Matrix3d f;
    f.col(0) = primary.normalized();
    f.col(1) = (secondary - secondary.dot(f.col(0)) * f.col(0)).normalized();
    f.col(2) = f.col(0).cross(f.col(1));
    return f;
}

// Which source joint each target joint follows, and the rotation that takes the source bone's
// rest direction onto the target's (the correction), matched body part by body part.
class JointMatcher {
  public:
    JointMatcher(const RestBody& source_body, const RestBody& target_body,
                 const Matrix3d& source_axes, const Matrix3d& target_axes,
                 std::vector<int>& source_joint, std::vector<Quaterniond>& correction)
        : S(source_body),
          T(target_body),
          source_axes_(source_axes),
          target_axes_(target_axes),
          source_joint_(source_joint),
          correction_(correction),
          inherit_(source_joint.size(), 0) {}

    // Pelvis: the hip line, then up.
    void MatchPelvis() {
        const Vector3d up = Vector3d::UnitZ();
        const Matrix3d c =
            BoneFrame(S.P(S.part(BodyPart::kLeftHip)) - S.P(S.part(BodyPart::kRightHip)), up) *
            BoneFrame(T.P(T.part(BodyPart::kLeftHip)) - T.P(T.part(BodyPart::kRightHip)), up)
                .transpose();
        const int tp = T.part(BodyPart::kPelvis);
        source_joint_[static_cast<size_t>(tp)] = S.part(BodyPart::kPelvis);
        correction_[static_cast<size_t>(tp)] =
            Quaterniond(source_axes_.transpose() * c * target_axes_).normalized();
    }

    // Spine: by arc length between pelvis, chest and head; then the head.
    void MatchSpine(int t_top, int s_top) {
        const std::vector<double> tu = T.SpineCoordinates(), su = S.SpineCoordinates();
        const auto& tsp = T.chains.spine;
        const auto& ssp = S.chains.spine;
        for (size_t i = 1; i + 1 < tsp.size() && ssp.size() >= 3; ++i) {
            // The source joint nearest in arc length; ties (joints on one spot) by position in
            // the chain.
            const auto cost = [&](size_t k) {
                return std::abs(su[k] - tu[i]) +
                       1e-3 *
                           std::abs(static_cast<double>(k) / static_cast<double>(ssp.size() - 1) -
                                    static_cast<double>(i) / static_cast<double>(tsp.size() - 1));
            };
            size_t best = 1;
            for (size_t k = 1; k + 1 < ssp.size(); ++k)
                if (cost(k) < cost(best)) best = k;
            Match(tsp[i], ssp[best], NextApart(T, tsp, i), NextApart(S, ssp, best), T.chains.left,
                  S.chains.left);
        }
        Match(T.part(BodyPart::kHead), S.part(BodyPart::kHead), t_top, s_top, T.chains.left,
              S.chains.left);
    }

    // Legs, part for part.
    void MatchLegs() {
        for (auto [hip, knee, ankle, toe] :
             {std::tuple{BodyPart::kLeftHip, BodyPart::kLeftKnee, BodyPart::kLeftFoot,
                         BodyPart::kLeftToe},
              std::tuple{BodyPart::kRightHip, BodyPart::kRightKnee, BodyPart::kRightFoot,
                         BodyPart::kRightToe}}) {
            const BodyPart chain[] = {hip, knee, ankle, toe};
            for (int k = 0; k < 4; ++k) {
                Match(T.part(chain[k]), S.part(chain[k]), k < 3 ? T.part(chain[k + 1]) : -1,
                      k < 3 ? S.part(chain[k + 1]) : -1, T.chains.left, S.chains.left);
            }
        }
    }

    // Arms, when both have them.
    void MatchArms() {
        for (size_t side = 0; side < 2; ++side) {
            const ArmChain& ta = T.chains.arm[side];
            const ArmChain& sa = S.chains.arm[side];
            if (!ta.found() || !sa.found()) continue;
            const Vector3d& tf = T.chains.forward;
            const Vector3d& sf = S.chains.forward;
            if (ta.clavicle >= 0 && sa.clavicle >= 0)
                Match(ta.clavicle, sa.clavicle, ta.shoulder, sa.shoulder, tf, sf);
            Match(ta.shoulder, sa.shoulder, ta.elbow, sa.elbow, tf, sf);
            Match(ta.elbow, sa.elbow, ta.wrist, sa.wrist, tf, sf);
            Match(ta.wrist, sa.wrist, ta.hand_end, sa.hand_end, tf, sf);
        }
    }

    // Other joints of the same name (fingers, face, props, between two rigs of one
    // convention) follow their namesakes; they and bone ends without a next joint keep the
    // correction of the matched joint above them.
    void MatchNamesakesAndInherit(const mocap::Skeleton& ts, const mocap::Skeleton& ss) {
        const int n = ts.num_joints();
        for (int t = 1; t < n; ++t) {
            if (source_joint_[static_cast<size_t>(t)] >= 0 || ts.is_end_site(t)) continue;
            const int s = ss.Find(ts.name(t));
            if (s < 0 || ss.is_end_site(s)) continue;
            source_joint_[static_cast<size_t>(t)] = s;
            inherit_[static_cast<size_t>(t)] = 1;
        }
        for (int t = 1; t < n; ++t) {
            if (!inherit_[static_cast<size_t>(t)]) continue;
            for (int a = ts.parent(t); a >= 0; a = ts.parent(a)) {
                if (source_joint_[static_cast<size_t>(a)] >= 0) {
                    correction_[static_cast<size_t>(t)] = correction_[static_cast<size_t>(a)];
                    break;
                }
            }
        }
    }

  private:
    // Matched joint t follows s; its bone runs t -> t_to, the source's s -> s_to.
    void Match(int t, int s, int t_to, int s_to, const Vector3d& t_second,
               const Vector3d& s_second) {
        if (t < 0 || s < 0) return;
        source_joint_[static_cast<size_t>(t)] = s;
        // Without a bone of some length on either side there is no direction to align.
        if (t_to < 0 || s_to < 0 || (T.P(t_to) - T.P(t)).norm() < 1e-4 ||
            (S.P(s_to) - S.P(s)).norm() < 1e-4) {
            inherit_[static_cast<size_t>(t)] = 1;
            return;
        }
        const Matrix3d c = BoneFrame(S.P(s_to) - S.P(s), s_second) *
                           BoneFrame(T.P(t_to) - T.P(t), t_second).transpose();
        correction_[static_cast<size_t>(t)] =
            Quaterniond(source_axes_.transpose() * c * target_axes_).normalized();
    }
    // The bone of a spine joint runs to the next spine joint at some distance (CMU's neck
    // sits exactly on its chest joint).
    static int NextApart(const RestBody& b, const std::vector<int>& chain, size_t k) {
        size_t m = k + 1;
        while (m + 1 < chain.size() && (b.P(chain[m]) - b.P(chain[k])).norm() < 0.01) ++m;
        return chain[m];
    }

    const RestBody& S;
    const RestBody& T;
    const Matrix3d& source_axes_;
    const Matrix3d& target_axes_;
    std::vector<int>& source_joint_;
    std::vector<Quaterniond>& correction_;
    std::vector<char> inherit_;
};

}  // namespace

Retargeter::Retargeter(const HumanoidSkeleton& source, const HumanoidSkeleton& target)
    : source_(source), target_(target) {
    source_axes_ = SceneAxes(source.up_axis);
    target_axes_ = SceneAxes(target.up_axis);
    const RestBody S(source_, source_axes_), T(target_, target_axes_);
    const mocap::Skeleton& ts = *target.skeleton;
    scale_ = T.LegLength() / S.LegLength();
    ankle_lift_m_ = T.AnkleHeight() - scale_ * S.AnkleHeight();
    target_from_source_ = Quaterniond(target_axes_.transpose() * source_axes_);

    const int n = ts.num_joints();
    source_joint_.assign(static_cast<size_t>(n), -1);
    correction_.assign(static_cast<size_t>(n), Quaterniond::Identity());
    JointMatcher matcher(S, T, source_axes_, target_axes_, source_joint_, correction_);
    matcher.MatchPelvis();
    matcher.MatchSpine(target.parts.head_top, source.parts.head_top);
    matcher.MatchLegs();
    matcher.MatchArms();
    matcher.MatchNamesakesAndInherit(ts, *source.skeleton);

    target_rig_.skeleton = target.skeleton;
    target_rig_.parts = target.parts;
    target_rig_.unit_to_m = target.unit_to_m;
    target_rig_.hip = {target.parts[BodyPart::kLeftHip], target.parts[BodyPart::kRightHip]};
    target_rig_.knee = {target.parts[BodyPart::kLeftKnee], target.parts[BodyPart::kRightKnee]};
    target_rig_.ankle = {target.parts[BodyPart::kLeftFoot], target.parts[BodyPart::kRightFoot]};
    target_rig_.toe = {target.parts[BodyPart::kLeftToe], target.parts[BodyPart::kRightToe]};
}

Eigen::Vector3d Retargeter::TargetAnkle(const Eigen::Vector3d& source_ankle) const {
    return scale_ * source_ankle + ankle_lift_m_ * Vector3d::UnitZ();
}

void Retargeter::RetargetPose(const anim::Pose& source, anim::Pose& target) const {
    const mocap::Skeleton& ss = *source_.skeleton;
    const mocap::Skeleton& ts = *target_.skeleton;
    thread_local std::vector<Quaterniond> ws, wt;
    thread_local Eigen::Matrix3Xd ps;
    anim::PoseJointRotations(ss, source, ws);
    anim::PoseJointPositions(ss, source, ps);
    const int n = ts.num_joints();
    wt.resize(static_cast<size_t>(n));
    target.rotations.resize(static_cast<size_t>(n));
    for (int t = 0; t < n; ++t) {
        const int s = source_joint_[static_cast<size_t>(t)];
        const int parent = ts.parent(t);
        Quaterniond& w = wt[static_cast<size_t>(t)];
        if (s >= 0)
            w = target_from_source_ * ws[static_cast<size_t>(s)] *
                correction_[static_cast<size_t>(t)];
        else
            w = parent < 0 ? Quaterniond::Identity() : wt[static_cast<size_t>(parent)];
        target.rotations[static_cast<size_t>(t)] =
            parent < 0 ? w : (wt[static_cast<size_t>(parent)].conjugate() * w).normalized();
    }
    // The hips where the source's are, scaled (the hips rather than the pelvis joint, which
    // rigs place differently): the root goes where that puts it.
    const double to_target_units = source_.unit_to_m / target_.unit_to_m;
    const Eigen::Matrix3d m = target_axes_.transpose() * source_axes_;
    auto place = [&](const Vector3d& source_point) -> Vector3d {
        return m * source_point * scale_ * to_target_units;
    };
    auto hips = [&](const Eigen::Matrix3Xd& p, const mocap::BodyPartMap& parts) -> Vector3d {
        return 0.5 * (p.col(parts[BodyPart::kLeftHip]) + p.col(parts[BodyPart::kRightHip]));
    };
    thread_local Eigen::Matrix3Xd pt;
    target.root_position.setZero();
    anim::PoseJointPositions(ts, target, pt);
    target.root_position = place(hips(ps, source_.parts)) - hips(pt, target_.parts);
    const Vector3d lift =
        target_axes_.transpose() * Vector3d::UnitZ() * ankle_lift_m_ / target_.unit_to_m;
    for (int side = 0; side < 2; ++side) {
        const int ankle = source_.parts[side == 0 ? BodyPart::kLeftFoot : BodyPart::kRightFoot];
        // Nearly no softening: the source's own leg already reached this far, scaled.
        anim::SolveLegIk(target_rig_, target, side, place(ps.col(ankle)) + lift, 1.0, nullptr,
                         0.003);
    }
}

mocap::Clip Retargeter::Retarget(const mocap::Clip& source) const {
    const mocap::Skeleton& ss = *source.skeleton;
    const mocap::Skeleton& ts = *target_.skeleton;
    mocap::Clip out;
    out.name = source.name;
    out.skeleton = target_.skeleton;
    out.frame_time_s = source.frame_time_s;
    out.unit_to_m = target_.unit_to_m;
    out.up_axis = target_.up_axis;
    const auto channels = static_cast<size_t>(ts.num_channels());
    out.values.assign(static_cast<size_t>(source.num_frames()) * channels, 0.0);
    anim::Pose target;
    for (int f = 0; f < source.num_frames(); ++f) {
        RetargetPose(anim::PoseFromChannels(ss, source.row(f)), target);
        double* row = out.row(f);
        anim::PoseToChannels(ts, target, f > 0 ? row - channels : nullptr, row);
    }
    return out;
}

}  // namespace mocapnav::retarget
