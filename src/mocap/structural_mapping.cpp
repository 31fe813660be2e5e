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

std::optional<BodyPartMap> MapInPose(const Skeleton& s, const std::vector<Vector3d>& pos,
                                     std::string* why) {
    const auto P = [&](int j) { return pos[static_cast<size_t>(j)]; };
    // The pelvis: the first joint (parents first) where three or more limbs part. A child
    // close to it that itself parts into limbs (iClone's Hip -> Pelvis -> thighs, Biped's
    // Pelvis -> Spine -> thighs) lends it those limbs.
    Vector3d lo = P(0), hi = P(0);
    for (const Vector3d& p : pos) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const double near = 0.15 * (hi - lo).norm();
    const auto long_children = [&](int j) {
        std::vector<int> out;
        for (int c : s.Children(j))
            if (Subtree(s, c).size() >= 3) out.push_back(c);
        return out;
    };
    const auto limbs_of = [&](int j) {
        std::vector<int> out;
        for (int c : long_children(j)) {
            const std::vector<int> sub = long_children(c);
            if ((P(c) - P(j)).norm() < near && sub.size() >= 2)
                out.insert(out.end(), sub.begin(), sub.end());
            else
                out.push_back(c);
        }
        return out;
    };
    int pelvis = -1;
    std::vector<int> limbs;
    for (int j = 0; j < s.num_joints() && pelvis < 0; ++j) {
        limbs = limbs_of(j);
        if (limbs.size() >= 3) pelvis = j;
    }
    if (pelvis < 0) {
        *why = "no joint where the legs and the spine part (three chains of 3 or more joints)";
        return std::nullopt;
    }
    // The spine is the largest limb; the legs the two others that reach farthest.
    std::sort(limbs.begin(), limbs.end(),
              [&](int a, int b) { return Subtree(s, a).size() > Subtree(s, b).size(); });
    const int spine_root = limbs[0];
    const auto reach = [&](int c) {
        double r = 0;
        for (int k : Subtree(s, c)) r = std::max(r, (P(k) - P(pelvis)).norm());
        return r;
    };
    std::sort(limbs.begin() + 1, limbs.end(), [&](int a, int b) { return reach(a) > reach(b); });
    Leg legs[2];
    Vector3d down = Vector3d::Zero();
    for (int i = 0; i < 2; ++i) {
        legs[i].root = limbs[static_cast<size_t>(1 + i)];
        // Roughly down first (farthest from the pelvis), refined once up is known.
        legs[i].chain = Chain(s, legs[i].root, [&](int k) { return (P(k) - P(pelvis)).norm(); });
        down += P(legs[i].chain.back()) - P(pelvis);
    }
    const Vector3d up = SnapToAxis(-down);
    for (Leg& leg : legs) {
        leg.chain = Chain(s, leg.root, [&](int k) { return -P(k).dot(up); });
        leg.chain.insert(leg.chain.begin(), pelvis);
        if (!SplitLeg(pos, leg, why)) return std::nullopt;
        if (!(P(leg.hip).dot(up) > P(leg.knee).dot(up) &&
              P(leg.knee).dot(up) > P(leg.ankle).dot(up))) {
            *why =
                fmt::format("the leg from '{}' does not run down hip, knee, ankle in the rest pose",
                            s.name(leg.root));
            return std::nullopt;
        }
    }
    // Spine to head: the chain to the highest point; the arms branch where two long limbs
    // leave it sideways.
    std::vector<int> spine = Chain(s, spine_root, [&](int k) { return P(k).dot(up); });
    spine.insert(spine.begin(), pelvis);
    int head = -1;
    for (int j : spine)
        if (!s.is_end_site(j) && NamePart(s.name(j)) == "head") head = j;
    if (head < 0) {
        head = s.is_end_site(spine.back()) ? s.parent(spine.back()) : spine.back();
    }
    const double leg_len = 0.5 * (legs[0].length + legs[1].length);
    int chest = -1;
    const auto reach_from = [&](int c, int from) {
        double r = 0;
        for (int k : Subtree(s, c)) r = std::max(r, (P(k) - P(from)).norm());
        return r;
    };
    for (size_t i = 1; i + 1 < spine.size() && chest < 0; ++i) {
        int arms = 0;
        for (int c : s.Children(spine[i]))
            if (c != spine[i + 1] && reach_from(c, spine[i]) > 0.4 * leg_len) ++arms;
        if (arms >= 2) chest = spine[i];
    }
    std::string chest_how = "where the arms branch from the spine";
    if (chest < 0) {
        // No arms: the spine joint at about 70% of the way from the pelvis to the head.
        double best = 1e300;
        const double target = P(pelvis).dot(up) + 0.7 * (P(head) - P(pelvis)).dot(up);
        for (int j : spine)
            if (j != pelvis && j != head && std::abs(P(j).dot(up) - target) < best) {
                best = std::abs(P(j).dot(up) - target);
                chest = j;
            }
        chest_how = "no arms: the spine joint 70% of the way to the head";
        if (chest < 0) chest = head;
    }
    // Left and right: forward from the feet to the toes; left = up x forward.
    Vector3d forward = Vector3d::Zero();
    for (const Leg& leg : legs) forward += P(leg.toe) - P(leg.ankle);
    forward -= forward.dot(up) * up;
    const Vector3d left = up.cross(forward);
    const double side0 = (P(legs[0].hip) - P(legs[1].hip)).dot(left);
    const int names0 = MajoritySide(s, legs[0].chain), names1 = MajoritySide(s, legs[1].chain);
    const int name_side = names0 != 0 && names0 == -names1 ? names0 : 0;  // +1: legs[0] left
    int geometry_side = 0;
    if (forward.norm() > 0.05 * leg_len && std::abs(side0) > 0.02 * leg_len)
        geometry_side = side0 > 0 ? 1 : -1;
    std::string side_how;
    double side_conf = 0.9;
    int side = geometry_side;
    if (geometry_side != 0 && name_side == geometry_side) {
        side_how = "rest pose side of the facing direction; names agree";
        side_conf = 1.0;
    } else if (geometry_side != 0 && name_side != 0) {
        side_how = "rest pose side of the facing direction; the names say the other side";
        side_conf = 0.5;
    } else if (geometry_side != 0) {
        side_how = "rest pose side of the facing direction";
    } else if (name_side != 0) {
        side = name_side;
        side_how = "names (the rest pose does not show the facing direction)";
        side_conf = 0.7;
    } else {
        side = 1;
        side_how = "a guess: neither the rest pose nor the names tell left from right";
        side_conf = 0.2;
    }
    const Leg& L = side > 0 ? legs[0] : legs[1];
    const Leg& R = side > 0 ? legs[1] : legs[0];
    BodyPartMap map;
    map.dialect = "structure";
    const auto set = [&](BodyPart part, int j, double conf, const std::string& how,
                         const char* word) {
        const bool named = word && NamePart(s.name(j)) == word;
        map.joint[static_cast<size_t>(part)] = j;
        map.match[static_cast<size_t>(part)] = {
            std::min(1.0, conf + (named ? 0.1 : 0)),
            how + (word ? (named ? "; name agrees" : "; name does not say") : "")};
    };
    set(BodyPart::kPelvis, pelvis, 0.9, "where the legs and the spine part", "pelvis");
    set(BodyPart::kHead, head, 0.9, "top of the spine chain (highest End Site)", "head");
    set(BodyPart::kSpine, chest, 0.8, chest_how, "spine");
    for (const auto& [leg, parts, tag] :
         {std::tuple{&L,
                     std::array{BodyPart::kLeftHip, BodyPart::kLeftKnee, BodyPart::kLeftFoot,
                                BodyPart::kLeftToe},
                     "left"},
          std::tuple{&R,
                     std::array{BodyPart::kRightHip, BodyPart::kRightKnee, BodyPart::kRightFoot,
                                BodyPart::kRightToe},
                     "right"}}) {
        const double c = 0.9 * side_conf;
        const std::string s_how = fmt::format(" ({} by {})", tag, side_how);
        set(parts[0], leg->hip, c, "start of the leg's two longest segments" + s_how, "thigh");
        set(parts[1], leg->knee, c, "between the leg's two longest segments" + s_how, "shin");
        set(parts[2], leg->ankle, c, "end of the leg's two longest segments" + s_how, "foot");
        set(parts[3], leg->toe, c, "the joint after the ankle" + s_how, nullptr);
    }
    for (int c : s.Children(head))
        if (s.is_end_site(c)) map.head_top = c;
    return map;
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
