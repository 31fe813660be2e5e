#include "mocap/humanoid_fixtures.h"

#include <cmath>
#include <functional>

#include <fmt/format.h>

namespace mocapnav::testing {
namespace {

struct J {
    std::string name, parent;
    double x, y, z;  // metres, Y up, facing +Z, left +X
    bool end = false;
    double ex = 0, ey = 0, ez = 0;  // End Site offset
};

std::string Replace(std::string s, const std::string& side) {
    const size_t at = s.find("{S}");
    if (at != std::string::npos) s.replace(at, 3, side);
    return s;
}

}  // namespace

std::string RoleName(const HumanoidConvention& c, const std::string& role, char side) {
    for (const auto& [r, name] : c.roles)
        if (r == role) return Replace(name, side == 'L' ? c.left : side == 'R' ? c.right : "");
    return "";
}

namespace {

// The part names of the limbs and spine, in role order, and the sides that fill {S}.
HumanoidConvention Make(std::string name, std::vector<std::string> names, std::string left,
                        std::string right, double unit_to_m) {
    static const char* kRoles[] = {"pelvis", "spine0",   "spine1",   "spine2",  "neck",
                                   "head",   "clavicle", "upperarm", "forearm", "hand",
                                   "hip",    "thigh",    "shin",     "foot",    "toe"};
    HumanoidConvention c;
    c.name = std::move(name);
    for (size_t i = 0; i < names.size(); ++i)
        if (!names[i].empty()) c.roles.emplace_back(kRoles[i], names[i]);
    c.left = std::move(left);
    c.right = std::move(right);
    c.unit_to_m = unit_to_m;
    return c;
}

}  // namespace

std::vector<HumanoidConvention> HumanoidConventions() {
    std::vector<HumanoidConvention> v;
    v.push_back({"mixamo",
                 {{"pelvis", "mixamorig:Hips"},
                  {"spine0", "mixamorig:Spine"},
                  {"spine1", "mixamorig:Spine1"},
                  {"spine2", "mixamorig:Spine2"},
                  {"neck", "mixamorig:Neck"},
                  {"head", "mixamorig:Head"},
                  {"clavicle", "mixamorig:{S}Shoulder"},
                  {"upperarm", "mixamorig:{S}Arm"},
                  {"forearm", "mixamorig:{S}ForeArm"},
                  {"hand", "mixamorig:{S}Hand"},
                  {"thigh", "mixamorig:{S}UpLeg"},
                  {"shin", "mixamorig:{S}Leg"},
                  {"foot", "mixamorig:{S}Foot"},
                  {"toe", "mixamorig:{S}ToeBase"}},
                 "Left",
                 "Right",
                 "",
                 false,
                 false,
                 false,
                 true,
                 false,
                 0.01});
    v.push_back({"unreal-mannequin",
                 {{"pelvis", "pelvis"},
                  {"spine0", "spine_01"},
                  {"spine1", "spine_02"},
                  {"spine2", "spine_03"},
                  {"neck", "neck_01"},
                  {"head", "head"},
                  {"clavicle", "clavicle_{S}"},
                  {"upperarm", "upperarm_{S}"},
                  {"forearm", "lowerarm_{S}"},
                  {"hand", "hand_{S}"},
                  {"thigh", "thigh_{S}"},
                  {"shin", "calf_{S}"},
                  {"foot", "foot_{S}"},
                  {"toe", "ball_{S}"}},
                 "l",
                 "r",
                 "root",
                 false,
                 false,
                 true,
                 false,
                 true,
                 0.01});
    v.push_back({"3dsmax-biped",
                 {{"pelvis", "Bip01 Pelvis"},
                  {"spine0", "Bip01 Spine"},
                  {"spine1", "Bip01 Spine1"},
                  {"spine2", "Bip01 Spine2"},
                  {"neck", "Bip01 Neck"},
                  {"head", "Bip01 Head"},
                  {"clavicle", "Bip01 {S} Clavicle"},
                  {"upperarm", "Bip01 {S} UpperArm"},
                  {"forearm", "Bip01 {S} Forearm"},
                  {"hand", "Bip01 {S} Hand"},
                  {"thigh", "Bip01 {S} Thigh"},
                  {"shin", "Bip01 {S} Calf"},
                  {"foot", "Bip01 {S} Foot"},
                  {"toe", "Bip01 {S} Toe0"}},
                 "L",
                 "R",
                 "",
                 true,
                 false,
                 false,
                 false,
                 false,
                 0.0254});
    v.push_back({"iclone-cc",
                 {{"pelvis", "CC_Base_Hip"},
                  {"spine0", "CC_Base_Waist"},
                  {"spine1", "CC_Base_Spine01"},
                  {"spine2", "CC_Base_Spine02"},
                  {"neck", "CC_Base_NeckTwist01"},
                  {"head", "CC_Base_Head"},
                  {"clavicle", "CC_Base_{S}_Clavicle"},
                  {"upperarm", "CC_Base_{S}_Upperarm"},
                  {"forearm", "CC_Base_{S}_Forearm"},
                  {"hand", "CC_Base_{S}_Hand"},
                  {"thigh", "CC_Base_{S}_Thigh"},
                  {"shin", "CC_Base_{S}_Calf"},
                  {"foot", "CC_Base_{S}_Foot"},
                  {"toe", "CC_Base_{S}_ToeBase"}},
                 "L",
                 "R",
                 "CC_Base_BoneRoot",
                 false,
                 true,
                 false,
                 true,
                 false,
                 0.01});
    v.push_back({"makehuman-no-toes",
                 {{"pelvis", "pelvis"},
                  {"spine0", "spine05"},
                  {"spine1", "spine03"},
                  {"spine2", "spine01"},
                  {"neck", "neck01"},
                  {"head", "head"},
                  {"clavicle", "clavicle.{S}"},
                  {"upperarm", "upperarm.{S}"},
                  {"forearm", "lowerarm.{S}"},
                  {"hand", "wrist.{S}"},
                  {"thigh", "upperleg.{S}"},
                  {"shin", "lowerleg.{S}"},
                  {"foot", "foot.{S}"},
                  {"toe", ""}},
                 "L",
                 "R",
                 "root",
                 false,
                 false,
                 false,
                 false,
                 false,
                 0.1});
    v.push_back({"xsens-mvn-z-up",
                 {{"pelvis", "Pelvis"},
                  {"spine0", "L5"},
                  {"spine1", "L3"},
                  {"spine2", "T8"},
                  {"neck", "Neck"},
                  {"head", "Head"},
                  {"clavicle", "{S}Shoulder"},
                  {"upperarm", "{S}UpperArm"},
                  {"forearm", "{S}ForeArm"},
                  {"hand", "{S}Hand"},
                  {"thigh", "{S}UpperLeg"},
                  {"shin", "{S}LowerLeg"},
                  {"foot", "{S}Foot"},
                  {"toe", "{S}Toe"}},
                 "Left",
                 "Right",
                 "",
                 false,
                 false,
                 false,
                 false,
                 true,
                 1.0});
    v.push_back({"optitrack-motive",
                 {{"pelvis", "Hip"},
                  {"spine0", "Ab"},
                  {"spine1", "Chest"},
                  {"spine2", ""},
                  {"neck", "Neck"},
                  {"head", "Head"},
                  {"clavicle", "{S}Shoulder"},
                  {"upperarm", "{S}UArm"},
                  {"forearm", "{S}FArm"},
                  {"hand", "{S}Hand"},
                  {"thigh", "{S}Thigh"},
                  {"shin", "{S}Shin"},
                  {"foot", "{S}Foot"},
                  {"toe", "{S}Toe"}},
                 "L",
                 "R",
                 "",
                 false,
                 false,
                 false,
                 false,
                 false,
                 1.0});
    v.push_back({"perception-neuron-hip-joint",
                 {{"pelvis", "Hips"},
                  {"spine0", "Spine"},
                  {"spine1", "Spine1"},
                  {"spine2", "Spine2"},
                  {"neck", "Neck"},
                  {"head", "Head"},
                  {"clavicle", "{S}Shoulder"},
                  {"upperarm", "{S}Arm"},
                  {"forearm", "{S}ForeArm"},
                  {"hand", "{S}Hand"},
                  {"hip", "{S}HipJoint"},
                  {"thigh", "{S}UpLeg"},
                  {"shin", "{S}Leg"},
                  {"foot", "{S}Foot"},
                  {"toe", "{S}ToeBase"}},
                 "Left",
                 "Right",
                 "",
                 false,
                 false,
                 false,
                 true,
                 false,
                 0.01});
    // MakeHuman's default skeleton: decimetres, an A-pose, toes and fingers.
    v.push_back(Make("makehuman-default-with-toes",
                     {"root", "spine05", "spine03", "spine01", "neck01", "head", "clavicle.{S}",
                      "upperarm01.{S}", "lowerarm01.{S}", "wrist.{S}", "pelvis.{S}",
                      "upperleg01.{S}", "lowerleg01.{S}", "foot.{S}", "toe1-1.{S}"},
                     "L", "R", 0.1));
    v.back().arm_down_deg = 45;
    v.back().fingers = true;
    v.push_back(Make("3dsmax-cat",
                     {"CATRigHub001", "CATRigSpine1", "CATRigSpine2", "CATRigHub002", "CATRigNeck1",
                      "CATRigHead", "CATRig{S}ArmCollarbone", "CATRig{S}Arm1", "CATRig{S}Arm2",
                      "CATRig{S}ArmPalm", "", "CATRig{S}Leg1", "CATRig{S}Leg2", "CATRig{S}LegAnkle",
                      "CATRig{S}LegDigit11"},
                     "L", "R", 0.0254));
    v.push_back(
        Make("motionbuilder-humanik",
             {"Character1_Hips", "Character1_Spine", "Character1_Spine1", "Character1_Spine2",
              "Character1_Neck", "Character1_Head", "Character1_{S}Shoulder", "Character1_{S}Arm",
              "Character1_{S}ForeArm", "Character1_{S}Hand", "", "Character1_{S}UpLeg",
              "Character1_{S}Leg", "Character1_{S}Foot", "Character1_{S}ToeBase"},
             "Left", "Right", 0.01));
    v.back().floor_root = "Character1_Reference";
    v.push_back(Make("rokoko",
                     {"Hips", "Spine", "Spine1", "Spine2", "Neck", "Head", "{S}Shoulder", "{S}Arm",
                      "{S}ForeArm", "{S}Hand", "", "{S}Thigh", "{S}Shin", "{S}Foot", "{S}Toe"},
                     "Left", "Right", 0.01));
    v.back().fingers = true;
    v.back().face = true;
    v.push_back(Make("vicon-blade-millimetres",
                     {"Hips", "Spine", "Spine1", "Spine2", "Neck", "Head", "{S}Shoulder", "{S}Arm",
                      "{S}ForeArm", "{S}Hand", "", "{S}UpLeg", "{S}Leg", "{S}Foot", "{S}ToeBase"},
                     "Left", "Right", 0.001));
    v.push_back(Make("truebones",
                     {"Hips", "Spine", "Spine1", "", "Neck", "Head", "{S}Collar", "{S}UpperArm",
                      "{S}LowerArm", "{S}Hand", "", "{S}UpLeg", "{S}LowLeg", "{S}Foot", "{S}Toes"},
                     "Left", "Right", 0.01));
    v.back().face = true;
    v.push_back(Make(
        "bandai-namco",
        {"Hips", "Spine", "Chest", "", "Neck", "Head", "Shoulder_{S}", "UpperArm_{S}",
         "LowerArm_{S}", "Hand_{S}", "", "UpperLeg_{S}", "LowerLeg_{S}", "Foot_{S}", "Toes_{S}"},
        "L", "R", 0.01));
    v.back().floor_root = "joint_Root";
    v.push_back(Make("sfu",
                     {"Hips", "Spine", "Spine1", "", "Neck", "Head", "{S}Shoulder", "{S}Arm",
                      "{S}ForeArm", "{S}Hand", "", "{S}UpLeg", "{S}Leg", "{S}Foot", "{S}ToeBase"},
                     "Left", "Right", 0.01));
    v.push_back(Make("accad-motionbuilder",
                     {"Hips", "Spine", "Spine1", "Spine2", "Neck", "Head", "{S}Shoulder", "{S}Arm",
                      "{S}ForeArm", "{S}Hand", "", "{S}UpLeg", "{S}Leg", "{S}Foot", "{S}ToeBase"},
                     "Left", "Right", 0.01));
    v.push_back(Make("cmu-asf-named",
                     {"hip", "lowerback", "upperback", "thorax", "lowerneck", "head", "{S}clavicle",
                      "{S}humerus", "{S}radius", "{S}wrist", "{S}hipjoint", "{S}femur", "{S}tibia",
                      "{S}foot", "{S}toes"},
                     "l", "r", 0.056444));
    v.push_back(Make("cmu-daz-friendly",
                     {"hip", "abdomen", "chest", "", "neck", "head", "{S}Collar", "{S}Shldr",
                      "{S}ForeArm", "{S}Hand", "", "{S}Thigh", "{S}Shin", "{S}Foot", ""},
                     "l", "r", 0.056444));
    return v;
}

std::string HumanoidBvh(const HumanoidConvention& c) {
    std::vector<J> js;
    const auto name = [&](const char* role, char side = 0) { return RoleName(c, role, side); };
    std::string parent;
    if (!c.floor_root.empty()) {
        js.push_back({c.floor_root, "", 0, 0, 0});
        parent = c.floor_root;
    }
    js.push_back({name("pelvis"), parent, 0, c.floor_root.empty() ? 0.0 : 0.95, 0});
    std::string leg_parent = name("pelvis"), spine_parent = name("pelvis");
    if (c.leg_under_pelvis_child) {
        js.push_back({"CC_Base_Pelvis", name("pelvis"), 0, -0.02, 0});
        leg_parent = "CC_Base_Pelvis";
    }
    std::string top = spine_parent;
    for (const char* r : {"spine0", "spine1", "spine2"}) {
        if (name(r).empty()) continue;
        js.push_back({name(r), top, 0, 0.12, 0});
        top = name(r);
    }
    if (c.thighs_under_spine) leg_parent = name("spine0");
    js.push_back({name("neck"), top, 0, 0.15, 0});
    js.push_back({name("head"), name("neck"), 0, 0.1, 0, true, 0, 0.18, 0});
    if (c.face) {  // a jaw and two eyes, below the top of the head
        js.push_back({name("head") + "Jaw", name("head"), 0, -0.02, 0.03, true, 0, -0.03, 0.08});
        for (double sx : {1.0, -1.0})
            js.push_back({name("head") + (sx > 0 ? "LeftEye" : "RightEye"), name("head"), sx * 0.03,
                          0.07, 0.08, true, 0, 0, 0.02});
    }
    for (char side : {'L', 'R'}) {
        const double sx = side == 'L' ? 1 : -1;
        js.push_back({name("clavicle", side), top, sx * 0.04, 0.1, 0});
        // The arm from the shoulder out, tilted down by arm_down_deg (an A-pose).
        const double down = c.arm_down_deg * 3.14159265358979323846 / 180;
        const double ax = sx * std::cos(down), ay = -std::sin(down);
        js.push_back({name("upperarm", side), name("clavicle", side), sx * 0.14, 0, 0});
        js.push_back({name("forearm", side), name("upperarm", side), 0.28 * ax, 0.28 * ay, 0});
        js.push_back({name("hand", side), name("forearm", side), 0.25 * ax, 0.25 * ay, 0,
                      !c.fingers, 0.08 * ax, 0.08 * ay, 0});
        if (c.fingers)
            for (int f = 0; f < 5; ++f) {
                const std::string base = name("hand", side) + fmt::format("Finger{}", f);
                js.push_back(
                    {base + "_1", name("hand", side), 0.06 * ax, 0.06 * ay, 0.03 - 0.015 * f});
                js.push_back({base + "_2", base + "_1", 0.03 * ax, 0.03 * ay, 0});
                js.push_back({base + "_3", base + "_2", 0.02 * ax, 0.02 * ay, 0, true, 0.02 * ax,
                              0.02 * ay, 0});
            }
        std::string p = leg_parent;
        const double hip_y = c.thighs_under_spine       ? -0.17
                             : c.leg_under_pelvis_child ? -0.03
                                                        : -0.05;
        if (!name("hip", side).empty()) {
            js.push_back({name("hip", side), p, 0, 0, 0});
            p = name("hip", side);
        }
        js.push_back({name("thigh", side), p, sx * 0.1, hip_y, 0});
        if (c.twist_siblings)
            js.push_back({"thigh_twist_01_" + std::string(side == 'L' ? c.left : c.right),
                          name("thigh", side), 0, -0.2, 0, true, 0, -0.05, 0});
        js.push_back({name("shin", side), name("thigh", side), 0, -0.42, 0});
        const bool toes = !name("toe", side).empty();
        js.push_back({name("foot", side), name("shin", side), 0, -0.42, 0, !toes, 0, -0.06, 0.15});
        if (toes)
            js.push_back({name("toe", side), name("foot", side), 0, -0.06, 0.12, true, 0, 0, 0.05});
    }
    const double k = 1 / c.unit_to_m;
    const auto axes = [&](double x, double y, double z) {
        return c.z_up ? fmt::format("{:.6f} {:.6f} {:.6f}", k * x, -k * z, k * y)
                      : fmt::format("{:.6f} {:.6f} {:.6f}", k * x, k * y, k * z);
    };
    std::string out = "HIERARCHY\n";
    int channels = 0;
    std::function<void(const J&, int)> write = [&](const J& j, int depth) {
        const std::string ind(static_cast<size_t>(depth), '\t');
        out += ind + (j.parent.empty() ? "ROOT " : "JOINT ") + j.name + "\n" + ind + "{\n";
        out += ind + "\tOFFSET " + axes(j.x, j.y, j.z) + "\n";
        if (j.parent.empty()) {
            out +=
                ind + "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
            channels += 6;
        } else {
            out += ind + "\tCHANNELS 3 Zrotation Xrotation Yrotation\n";
            channels += 3;
        }
        for (const J& c2 : js)
            if (c2.parent == j.name) write(c2, depth + 1);
        if (j.end)
            out += ind + "\tEnd Site\n" + ind + "\t{\n" + ind + "\t\tOFFSET " +
                   axes(j.ex, j.ey, j.ez) + "\n" + ind + "\t}\n";
        out += ind + "}\n";
    };
    write(js.front(), 0);
    const J& root = js.front();
    out += "MOTION\nFrames: 2\nFrame Time: 0.0333333\n";
    for (int f = 0; f < 2; ++f) {
        std::string row =
            axes(root.x, root.y + (c.floor_root.empty() ? 0.95 : 0.0), root.z + 0.1 * f);
        for (int i = 6; i < channels; ++i) row += " 0";
        out += row + " 0 0 0\n";
    }
    return out;
}

}  // namespace mocapnav::testing
