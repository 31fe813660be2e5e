#include "mocap/structural_mapping.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "mocap/joint_names.h"

namespace mocapnav::mocap {
namespace {

using Eigen::Vector3d;

// Every joint of j's subtree (j first).
std::vector<int> Subtree(const Skeleton& s, int j) {
    std::vector<int> out{j};
    for (size_t i = 0; i < out.size(); ++i)
        for (int c : s.Children(out[i])) out.push_back(c);
    return out;
}

// The child of j whose subtree holds the point that scores highest.
template <typename Score>
int BestChild(const Skeleton& s, int j, Score score) {
    int best = -1;
    double best_score = -1e300;
    for (int c : s.Children(j)) {
        for (int k : Subtree(s, c)) {
            if (score(k) > best_score) {
                best_score = score(k);
                best = c;
            }
        }
    }
    return best;
}

// From j, the chain that keeps to the highest-scoring points, down to a leaf.
template <typename Score>
std::vector<int> Chain(const Skeleton& s, int j, Score score) {
    std::vector<int> chain{j};
    for (int c = BestChild(s, j, score); c >= 0; c = BestChild(s, c, score)) chain.push_back(c);
    return chain;
}

Vector3d SnapToAxis(const Vector3d& v) {
    Eigen::Index axis = 0;
    v.cwiseAbs().maxCoeff(&axis);
    Vector3d a = Vector3d::Zero();
    a[axis] = v[axis] > 0 ? 1 : -1;
    // A rest pose stands along an axis; a tilted one keeps its own direction.
    return a.dot(v.normalized()) > std::cos(0.5) ? a : v.normalized();
}

struct Leg {
    int root = -1;
    std::vector<int> chain;
    int hip = -1, knee = -1, ankle = -1, toe = -1;
    double length = 0;
};

// Hip, knee and ankle: the ends of the chain's two longest consecutive segments, with joints
// at the same place (twist or roll joints) counted once; the toe is the next joint.
bool SplitLeg(const std::vector<Vector3d>& pos, Leg& leg, std::string* why) {
    std::vector<int> at;  // the chain's distinct places
    double total = 0;
    for (size_t i = 1; i < leg.chain.size(); ++i)
        total +=
            (pos[static_cast<size_t>(leg.chain[i])] - pos[static_cast<size_t>(leg.chain[i - 1])])
                .norm();
    for (int j : leg.chain) {
        if (!at.empty() &&
            (pos[static_cast<size_t>(j)] - pos[static_cast<size_t>(at.back())]).norm() <
                0.01 * total)
            continue;
        at.push_back(j);
    }
    if (at.size() < 4) {
        *why = fmt::format(
            "a leg chain from joint {} has {} distinct joints, fewer than hip, "
            "knee, ankle and toe",
            leg.root, at.size());
        return false;
    }
    const auto len = [&](size_t i) {
        return (pos[static_cast<size_t>(at[i + 1])] - pos[static_cast<size_t>(at[i])]).norm();
    };
    size_t best = 0;
    for (size_t i = 0; i + 2 < at.size(); ++i)
        if (len(i) + len(i + 1) > len(best) + len(best + 1)) best = i;
    if (best + 3 >= at.size()) {
        *why = "a leg ends at its ankle: no toe or foot End Site after it";
        return false;
    }
    leg.hip = at[best];
    leg.knee = at[best + 1];
    leg.ankle = at[best + 2];
    leg.toe = at[best + 3];
    leg.length = len(best) + len(best + 1);
    return true;
}

int MajoritySide(const Skeleton& s, const std::vector<int>& joints) {
    int score = 0;
    for (int j : joints) {
        const Side side = NameSide(s.name(j));
        score += side == Side::kLeft ? 1 : side == Side::kRight ? -1 : 0;
    }
    return score > 0 ? 1 : score < 0 ? -1 : 0;
}

std::optional<BodyPartMap> MapInPose(const Skeleton& s, const std::vector<Vector3d>& pos,
                                     std::string* why);

}  // namespace

std::vector<Vector3d> RestPositions(const Skeleton& s) {
    std::vector<Vector3d> p(static_cast<size_t>(s.num_joints()));
    for (int j = 0; j < s.num_joints(); ++j)
        p[static_cast<size_t>(j)] =
            (s.parent(j) < 0 ? Vector3d::Zero() : p[static_cast<size_t>(s.parent(j))]) +
            s.offset(j);
    return p;
}

std::optional<BodyPartMap> MapByStructure(const Skeleton& s, std::string* why,
                                          const std::vector<Vector3d>* pose) {
    std::string ignored;
    if (!why) why = &ignored;
    std::optional<BodyPartMap> map = MapInPose(s, RestPositions(s), why);
    if (map || !pose || pose->size() != static_cast<size_t>(s.num_joints())) return map;
    std::string in_pose;
    map = MapInPose(s, *pose, &in_pose);
    if (map)
        for (PartMatch& m : map->match)
            m.how += " (in the first frame: the rest pose does not stand)";
    else
        *why += "; nor in the first frame: " + in_pose;
    return map;
}

namespace {

// The five jobs of mapping a skeleton by its structure, in order, on one pose.
class StructureMapper {
  public:
    StructureMapper(const Skeleton& s, const std::vector<Vector3d>& pos, std::string* why)
        : s_(s), pos_(pos), why_(why) {}

    std::optional<BodyPartMap> Map() {
        if (!FindPelvis() || !FindLegs()) return std::nullopt;
        FindHeadAndChest();
        VoteSide();
        return FillMap();
    }

  private:
    Vector3d P(int j) const { return pos_[static_cast<size_t>(j)]; }
    // How far the subtree of c reaches from joint `from`.
    double ReachFrom(int c, int from) const {
        double r = 0;
        for (int k : Subtree(s_, c)) r = std::max(r, (P(k) - P(from)).norm());
        return r;
    }
    std::vector<int> LongChildren(int j) const {
        std::vector<int> out;
        for (int c : s_.Children(j))
            if (Subtree(s_, c).size() >= 3) out.push_back(c);
        return out;
    }

    // 1. The pelvis: the first joint (parents first) where three or more limbs part. A child
    // close to it that itself parts into limbs (iClone's Hip -> Pelvis -> thighs, Biped's
    // Pelvis -> Spine -> thighs) lends it those limbs.
    bool FindPelvis() {
        Vector3d lo = P(0), hi = P(0);
        for (const Vector3d& p : pos_) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        const double near = 0.15 * (hi - lo).norm();
        const auto limbs_of = [&](int j) {
            std::vector<int> out;
            for (int c : LongChildren(j)) {
                const std::vector<int> sub = LongChildren(c);
                if ((P(c) - P(j)).norm() < near && sub.size() >= 2)
                    out.insert(out.end(), sub.begin(), sub.end());
                else
                    out.push_back(c);
            }
            return out;
        };
        for (int j = 0; j < s_.num_joints() && pelvis_ < 0; ++j) {
            limbs_ = limbs_of(j);
            if (limbs_.size() >= 3) pelvis_ = j;
        }
        if (pelvis_ < 0)
            *why_ = "no joint where the legs and the spine part (three chains of 3 or more joints)";
        return pelvis_ >= 0;
    }

    // 2. The legs and the up axis. The spine is the largest limb; the legs the two others that
    // reach farthest, each followed roughly down first, then down the up axis they imply.
    bool FindLegs() {
        std::sort(limbs_.begin(), limbs_.end(),
                  [&](int a, int b) { return Subtree(s_, a).size() > Subtree(s_, b).size(); });
        std::sort(limbs_.begin() + 1, limbs_.end(),
                  [&](int a, int b) { return ReachFrom(a, pelvis_) > ReachFrom(b, pelvis_); });
        Vector3d down = Vector3d::Zero();
        for (int i = 0; i < 2; ++i) {
            legs_[i].root = limbs_[static_cast<size_t>(1 + i)];
            legs_[i].chain =
                Chain(s_, legs_[i].root, [&](int k) { return (P(k) - P(pelvis_)).norm(); });
            down += P(legs_[i].chain.back()) - P(pelvis_);
        }
        up_ = SnapToAxis(-down);
        for (Leg& leg : legs_) {
            leg.chain = Chain(s_, leg.root, [&](int k) { return -P(k).dot(up_); });
            leg.chain.insert(leg.chain.begin(), pelvis_);
            if (!SplitLeg(pos_, leg, why_)) return false;
            if (!(P(leg.hip).dot(up_) > P(leg.knee).dot(up_) &&
                  P(leg.knee).dot(up_) > P(leg.ankle).dot(up_))) {
                *why_ = fmt::format(
                    "the leg from '{}' does not run down hip, knee, ankle in the rest pose",
                    s_.name(leg.root));
                return false;
            }
        }
        leg_len_ = 0.5 * (legs_[0].length + legs_[1].length);
        return true;
    }

    // 3. Spine to head: the chain to the highest point (a joint named the head on it wins);
    // the chest where two long limbs, the arms, leave it sideways.
    void FindHeadAndChest() {
        const std::vector<int> spine = SpineToHead();
        for (size_t i = 1; i + 1 < spine.size() && chest_ < 0; ++i) {
            int arms = 0;
            for (int c : s_.Children(spine[i]))
                if (c != spine[i + 1] && ReachFrom(c, spine[i]) > 0.4 * leg_len_) ++arms;
            if (arms >= 2) chest_ = spine[i];
        }
        if (chest_ >= 0) return;
        // No arms: the spine joint at about 70% of the way from the pelvis to the head.
        double best = 1e300;
        const double target = P(pelvis_).dot(up_) + 0.7 * (P(head_) - P(pelvis_)).dot(up_);
        for (int j : spine)
            if (j != pelvis_ && j != head_ && std::abs(P(j).dot(up_) - target) < best) {
                best = std::abs(P(j).dot(up_) - target);
                chest_ = j;
            }
        chest_how_ = "no arms: the spine joint 70% of the way to the head";
        if (chest_ < 0) chest_ = head_;
    }

    // The spine chain from the pelvis to the head, which it sets: the highest chain (a joint on
    // it named the head wins), or the chain to a joint named the head off it (NamedHead).
    std::vector<int> SpineToHead() {
        std::vector<int> spine = Chain(s_, limbs_[0], [&](int k) { return P(k).dot(up_); });
        spine.insert(spine.begin(), pelvis_);
        for (int j : spine)
            if (!s_.is_end_site(j) && NamePart(s_.name(j)) == "head") head_ = j;
        if (head_ < 0 && (head_ = NamedHead()) >= 0) {
            head_named_ = true;
            return PathFromPelvis(head_);
        }
        if (head_ < 0)
            head_ = s_.is_end_site(spine.back()) ? s_.parent(spine.back()) : spine.back();
        return spine;
    }

    // A joint off the highest chain that names itself the head (CC_Base_Head, where a
    // breast's End Site stands higher): the name wins when it is the only such chain and the
    // joint stands well above the pelvis in this pose. -1 when none does.
    int NamedHead() const {
        int head = -1;
        for (int j = 0; j < s_.num_joints(); ++j) {
            if (s_.is_end_site(j) || NamePart(s_.name(j)) != "head") continue;
            if (head >= 0 && !s_.IsAncestorOrSelf(head, j)) return -1;  // two heads: ambiguous
            if (head < 0) head = j;
        }
        if (head < 0 || !s_.IsAncestorOrSelf(pelvis_, head)) return -1;
        return (P(head) - P(pelvis_)).dot(up_) > 0.4 * leg_len_ ? head : -1;
    }
    std::vector<int> PathFromPelvis(int j) const {
        std::vector<int> path;
        for (int a = j; a >= 0 && a != pelvis_; a = s_.parent(a)) path.push_back(a);
        path.push_back(pelvis_);
        return {path.rbegin(), path.rend()};
    }

    // 4. Left and right: forward from the feet to the toes, left = up x forward, voted with
    // the joints' names.
    void VoteSide() {
        Vector3d forward = Vector3d::Zero();
        for (const Leg& leg : legs_) forward += P(leg.toe) - P(leg.ankle);
        forward -= forward.dot(up_) * up_;
        const Vector3d left = up_.cross(forward);
        const double side0 = (P(legs_[0].hip) - P(legs_[1].hip)).dot(left);
        const int names0 = MajoritySide(s_, legs_[0].chain),
                  names1 = MajoritySide(s_, legs_[1].chain);
        const int name_side = names0 != 0 && names0 == -names1 ? names0 : 0;  // +1: legs[0] left
        int geometry_side = 0;
        if (forward.norm() > 0.05 * leg_len_ && std::abs(side0) > 0.02 * leg_len_)
            geometry_side = side0 > 0 ? 1 : -1;
        side_ = geometry_side;
        if (geometry_side != 0 && name_side == geometry_side) {
            side_how_ = "rest pose side of the facing direction; names agree";
            side_conf_ = 1.0;
        } else if (geometry_side != 0 && name_side != 0) {
            side_how_ = "rest pose side of the facing direction; the names say the other side";
            side_conf_ = 0.5;
        } else if (geometry_side != 0) {
            side_how_ = "rest pose side of the facing direction";
        } else if (name_side != 0) {
            side_ = name_side;
            side_how_ = "names (the rest pose does not show the facing direction)";
            side_conf_ = 0.7;
        } else {
            side_ = 1;
            side_how_ = "a guess: neither the rest pose nor the names tell left from right";
            side_conf_ = 0.2;
        }
    }

    // 5. The map, each part with how it was found and how sure that is.
    static constexpr const char* kNamedHead =
        "named the head, above the pelvis (the highest End Site is not on its chain)";
    static constexpr const char* kHighestHead = "top of the spine chain (highest End Site)";
    BodyPartMap FillMap() const {
        BodyPartMap map;
        map.dialect = "structure";
        const auto set = [&](BodyPart part, int j, double conf, const std::string& how,
                             const char* word) {
            const bool named = word && NamePart(s_.name(j)) == word;
            map.joint[static_cast<size_t>(part)] = j;
            map.match[static_cast<size_t>(part)] = {
                std::min(1.0, conf + (named ? 0.1 : 0)),
                how + (word ? (named ? "; name agrees" : "; name does not say") : "")};
        };
        set(BodyPart::kPelvis, pelvis_, 0.9, "where the legs and the spine part", "pelvis");
        set(BodyPart::kHead, head_, 0.9, head_named_ ? kNamedHead : kHighestHead, "head");
        set(BodyPart::kSpine, chest_, 0.8, chest_how_, "spine");
        const Leg& L = side_ > 0 ? legs_[0] : legs_[1];
        const Leg& R = side_ > 0 ? legs_[1] : legs_[0];
        for (const auto& [leg, parts, tag] :
             {std::tuple{&L,
                         std::array{BodyPart::kLeftHip, BodyPart::kLeftKnee, BodyPart::kLeftFoot,
                                    BodyPart::kLeftToe},
                         "left"},
              std::tuple{&R,
                         std::array{BodyPart::kRightHip, BodyPart::kRightKnee, BodyPart::kRightFoot,
                                    BodyPart::kRightToe},
                         "right"}}) {
            const double c = 0.9 * side_conf_;
            const std::string s_how = fmt::format(" ({} by {})", tag, side_how_);
            set(parts[0], leg->hip, c, "start of the leg's two longest segments" + s_how, "thigh");
            set(parts[1], leg->knee, c, "between the leg's two longest segments" + s_how, "shin");
            set(parts[2], leg->ankle, c, "end of the leg's two longest segments" + s_how, "foot");
            set(parts[3], leg->toe, c, "the joint after the ankle" + s_how, nullptr);
        }
        for (int c : s_.Children(head_))
            if (s_.is_end_site(c)) map.head_top = c;
        return map;
    }

    const Skeleton& s_;
    const std::vector<Vector3d>& pos_;
    std::string* why_;
    int pelvis_ = -1, head_ = -1, chest_ = -1;
    bool head_named_ = false;
    std::vector<int> limbs_;
    Leg legs_[2];
    Vector3d up_ = Vector3d::UnitY();
    double leg_len_ = 0;
    std::string chest_how_ = "where the arms branch from the spine";
    int side_ = 1;
    std::string side_how_;
    double side_conf_ = 0.9;
};

std::optional<BodyPartMap> MapInPose(const Skeleton& s, const std::vector<Vector3d>& pos,
                                     std::string* why) {
    return StructureMapper(s, pos, why).Map();
}

}  // namespace

RestGeometry MeasureRestPose(const Skeleton& s, const BodyPartMap& map) {
    const std::vector<Vector3d> pos = RestPositions(s);
    const auto P = [&](BodyPart b) { return pos[static_cast<size_t>(map[b])]; };
    RestGeometry g;
    const Vector3d down =
        0.5 * (P(BodyPart::kLeftFoot) + P(BodyPart::kRightFoot)) - P(BodyPart::kPelvis);
    g.up = SnapToAxis(-down);
    g.leg_length = 0.5 * ((P(BodyPart::kLeftKnee) - P(BodyPart::kLeftHip)).norm() +
                          (P(BodyPart::kLeftFoot) - P(BodyPart::kLeftKnee)).norm() +
                          (P(BodyPart::kRightKnee) - P(BodyPart::kRightHip)).norm() +
                          (P(BodyPart::kRightFoot) - P(BodyPart::kRightKnee)).norm());
    double low = 1e300;
    for (BodyPart b :
         {BodyPart::kLeftFoot, BodyPart::kRightFoot, BodyPart::kLeftToe, BodyPart::kRightToe})
        low = std::min(low, P(b).dot(g.up));
    const Vector3d top =
        map.head_top >= 0 ? pos[static_cast<size_t>(map.head_top)] : P(BodyPart::kHead);
    g.stature = top.dot(g.up) - low;
    return g;
}

double GuessUnitFromSkeleton(const Skeleton& s, const BodyPartMap& map) {
    const double leg = MeasureRestPose(s, map).leg_length;
    if (!(leg > 0)) return 0;
    double best = 1, best_err = 1e300;
    for (double unit : {1.0, 0.1, 0.01, 0.001, 0.0254, 0.056444}) {
        const double err = std::abs(std::log(leg * unit / 0.85));
        if (err < best_err) {
            best_err = err;
            best = unit;
        }
    }
    return best;
}

}  // namespace mocapnav::mocap
