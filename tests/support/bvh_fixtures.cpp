#include "support/bvh_fixtures.h"

#include <cmath>
#include <functional>
#include <map>

#include <fmt/format.h>

namespace mocapnav::testing {
namespace {

struct Names {
    std::string top, pelvis, lhipjoint, lhip, lknee, lfoot, ltoe, rhipjoint, rhip, rknee, rfoot,
        rtoe, lowback, chest, head, childless;
};

Names DialectNames(const std::string& d) {
    if (d == "cmu-motionbuilder")
        return {"",           "Hips",     "LHipJoint",   "LeftUpLeg",
                "LeftLeg",    "LeftFoot", "LeftToeBase", "RHipJoint",
                "RightUpLeg", "RightLeg", "RightFoot",   "RightToeBase",
                "LowerBack",  "Spine1",   "Head",        ""};
    if (d == "cmu-3dsmax")
        return {"",          "Hips",      "LHipJoint", "LeftHip",   "LeftKnee",   "LeftAnkle",
                "LeftToe",   "RHipJoint", "RightHip",  "RightKnee", "RightAnkle", "RightToe",
                "lowerback", "Chest2",    "Head",      ""};
    if (d == "cmu-asf")
        return {"",          "hip",       "lhipjoint", "lfemur", "ltibia", "lfoot",
                "ltoes",     "rhipjoint", "rfemur",    "rtibia", "rfoot",  "rtoes",
                "lowerback", "thorax",    "head",      ""};
    if (d == "daz-poser")
        return {"",       "hip",   "lButtock", "lThigh", "lShin",   "lFoot", "",     "rButtock",
                "rThigh", "rShin", "rFoot",    "",       "abdomen", "chest", "head", ""};
    if (d == "bandai-namco")
        return {"joint_Root", "Hips",       "",       "UpperLeg_L",
                "LowerLeg_L", "Foot_L",     "Toes_L", "",
                "UpperLeg_R", "LowerLeg_R", "Foot_R", "Toes_R",
                "Spine",      "Chest",      "Head",   ""};
    if (d == "sfu")
        return {"",           "Hips",         "",      "LeftUpLeg",  "LeftLeg",
                "LeftFoot",   "LeftToeBase",  "",      "RightUpLeg", "RightLeg",
                "RightFoot",  "RightToeBase", "Spine", "Spine1",     "Head",
                "L_Wrist_End"};
    return {};
}

}  // namespace

std::vector<FixtureJoint> FixtureSkeleton(const std::string& dialect) {
    const Names n = DialectNames(dialect);
    std::vector<FixtureJoint> j;
    if (!n.top.empty()) j.push_back({n.top, "", {0, 0, 0}});
    j.push_back({n.pelvis, n.top, {0, 0, 0}});
    for (int side = 0; side < 2; ++side) {
        const double s = side == 0 ? 1 : -1;
        const std::string& hipjoint = side == 0 ? n.lhipjoint : n.rhipjoint;
        std::string parent = n.pelvis;
        if (!hipjoint.empty()) {
            j.push_back({hipjoint, parent, {0, 0, 0}});
            parent = hipjoint;
        }
        const std::string hip = side == 0 ? n.lhip : n.rhip, knee = side == 0 ? n.lknee : n.rknee,
                          foot = side == 0 ? n.lfoot : n.rfoot, toe = side == 0 ? n.ltoe : n.rtoe;
        j.push_back({hip, parent, {s * 1.6, -1.8, 0.6}});
        j.push_back({knee, hip, {0, -7.4, 0}});
        j.push_back({foot, knee, {0, -7.3, 0}, toe.empty()});
        if (!toe.empty()) j.push_back({toe, foot, {0, -0.6, 2.1}, true});
    }
    j.push_back({n.lowback, n.pelvis, {0, 2.0, 0}});
    j.push_back({n.chest, n.lowback, {0, 4.0, 0}});
    j.push_back({n.head, n.chest, {0, 4.5, 0}, true});
    if (!n.childless.empty()) j.push_back({n.childless, n.chest, {3.0, 0, 0}});
    return j;
}

std::string FixtureBvh(const std::vector<FixtureJoint>& joints, const FixtureStyle& style) {
    std::string out;
    int line = 0;
    auto emit = [&](int depth, const std::string& text) {
        std::string ind;
        for (int i = 0; i < depth; ++i) ind += style.indent;
        const std::string eol = style.mixed_eol ? (line % 2 ? "\r\n" : "\n") : style.eol;
        out += ind + text + eol;
        ++line;
    };
    auto rot = [](const std::string& order) {
        std::string s;
        for (char c : order) s += fmt::format(" {}rotation", c);
        return s;
    };
    int channels = 0;
    std::function<void(size_t, int)> write = [&](size_t i, int depth) {
        const FixtureJoint& jt = joints[i];
        const bool root = jt.parent.empty();
        emit(depth, (root ? "ROOT " : "JOINT ") + jt.name);
        emit(depth, "{");
        emit(depth + 1, fmt::format("OFFSET {} {} {}", jt.offset[0], jt.offset[1], jt.offset[2]));
        if (root || style.six_channels_everywhere) {
            emit(depth + 1, "CHANNELS 6 Xposition Yposition Zposition" +
                                rot(root ? style.root_rotation : style.rotation));
            channels += 6;
        } else {
            emit(depth + 1, "CHANNELS 3" + rot(style.rotation));
            channels += 3;
        }
        for (size_t k = 0; k < joints.size(); ++k) {
            if (joints[k].parent == jt.name && !jt.name.empty()) write(k, depth + 1);
        }
        if (jt.end_site) {
            emit(depth + 1, "End Site");
            emit(depth + 1, "{");
            emit(depth + 2, "OFFSET 0 1.5 0");
            emit(depth + 1, "}");
        }
        emit(depth, "}");
    };
    emit(0, "HIERARCHY");
    write(0, 0);
    emit(0, "MOTION");
    emit(0, "Frames:" + style.header_sep + std::to_string(style.frames));
    emit(0, "Frame Time:" + style.header_sep + fmt::format("{}", style.frame_time));
    // Values in the order the channels were written (depth-first), computed by walking again.
    for (int f = 0; f < style.frames; ++f) {
        std::string row;
        std::function<void(size_t)> values = [&](size_t i) {
            const FixtureJoint& jt = joints[i];
            const bool root = jt.parent.empty();
            if (root || style.six_channels_everywhere) {
                if (root) {
                    row += fmt::format("0 {} {} ", 16.5, 0.5 * f);  // forward along +Z
                } else {
                    row += fmt::format("{} {} {} ", jt.offset[0], jt.offset[1], jt.offset[2]);
                }
            }
            const bool knee = jt.name.find("Leg") != std::string::npos ||
                              jt.name.find("Knee") != std::string::npos ||
                              jt.name.find("tibia") != std::string::npos ||
                              jt.name.find("Shin") != std::string::npos;
            const double bend = knee && jt.name.find("Up") == std::string::npos ? 10.0 * f : 0.0;
            for (char c : root ? style.root_rotation : style.rotation)
                row += fmt::format("{} ", c == 'X' ? bend : 0.0);
            for (size_t k = 0; k < joints.size(); ++k) {
                if (joints[k].parent == jt.name) values(k);
            }
        };
        values(0);
        row.pop_back();
        emit(0, row);
    }
    return out;
}

}  // namespace mocapnav::testing
