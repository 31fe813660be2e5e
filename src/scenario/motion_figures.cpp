#include "scenario/motion_figures.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "report/figure.h"

namespace mocapnav::scenario {
namespace {

// The wrist joint of each side by its name (CMU and most tools: LeftHand, RightHand), or -1.
std::array<int, 2> Wrists(const mocap::Skeleton& s) {
    std::array<int, 2> out = {-1, -1};
    for (int j = 0; j < s.num_joints(); ++j) {
        std::string n = s.name(j);
        std::transform(n.begin(), n.end(), n.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (n == "lefthand" || n == "l_hand" || n == "lhand") out[0] = j;
        if (n == "righthand" || n == "r_hand" || n == "rhand") out[1] = j;
    }
    return out;
}

// Per side, the ankle's and the wrist's height over time, and where the foot is planted and
// the hand rests on the floor (marks below zero).
struct ContactSeries {
    report::Series foot[2], hand[2], planted[2], resting[2];
};

ContactSeries MeasureContacts(const anim::CharacterRig& rig,
                              const synthesis::SynthesisResult& motion) {
    constexpr double kHandRadius = 0.045, kOnFloor = 0.03;
    const std::array<int, 2> wrist = Wrists(*rig.skeleton);
    ContactSeries c;
    Eigen::Matrix3Xd p;
    for (size_t f = 0; f < motion.frames.size(); ++f) {
        const double t = static_cast<double>(f) / motion.fps;
        anim::PoseJointPositions(*rig.skeleton, motion.frames[f].pose, p);
        for (int side = 0; side < 2; ++side) {
            const auto k = static_cast<size_t>(side);
            c.foot[k].x.push_back(t);
            c.foot[k].y.push_back(p(1, rig.ankle[k]) * rig.unit_to_m);
            if (motion.frames[f].contact[k] > 0.5) {
                c.planted[k].x.push_back(t);
                c.planted[k].y.push_back(-0.03 * (side + 1));
            }
            if (wrist[k] < 0) continue;
            const double h = p(1, wrist[k]) * rig.unit_to_m;
            c.hand[k].x.push_back(t);
            c.hand[k].y.push_back(h);
            if (h - kHandRadius <= kOnFloor) {
                c.resting[k].x.push_back(t);
                c.resting[k].y.push_back(-0.03 * (side + 3));
            }
        }
    }
    return c;
}

// The series titled and coloured by side, and the segments marked where they start.
void AddContactSeries(ContactSeries& c, const synthesis::SynthesisResult& motion,
                      report::Panel& panel) {
    const char* side_name[2] = {"left", "right"};
    const char* foot_color[2] = {"#1f77b4", "#d62728"};
    const char* hand_color[2] = {"#17becf", "#ff7f0e"};
    for (int side = 0; side < 2; ++side) {
        const auto k = static_cast<size_t>(side);
        c.foot[k].title = fmt::format("{} ankle", side_name[k]);
        c.foot[k].color = foot_color[k];
        c.planted[k].title = fmt::format("{} foot planted", side_name[k]);
        c.planted[k].color = foot_color[k];
        c.planted[k].style = "points pt 5 ps 0.35";
        c.hand[k].title = fmt::format("{} wrist", side_name[k]);
        c.hand[k].color = hand_color[k];
        c.resting[k].title = fmt::format("{} hand or forearm on the floor", side_name[k]);
        c.resting[k].color = hand_color[k];
        c.resting[k].style = "points pt 5 ps 0.35";
        for (report::Series* s : {&c.foot[k], &c.planted[k], &c.hand[k], &c.resting[k]})
            if (!s->x.empty()) panel.series.push_back(std::move(*s));
    }
    for (const synthesis::SegmentSynthesis& s : motion.segments) {
        if (s.last_frame < s.first_frame) continue;
        const double t = s.first_frame / motion.fps;
        panel.extra.push_back(fmt::format(
            "set arrow from {0},graph 0 to {0},graph 1 nohead lc rgb '#aaaaaa' dt 2", t));
        panel.extra.push_back(
            fmt::format("set label '{}' at {},graph 0.96 offset 0.3,0 tc rgb '{}'", s.label, t,
                        report::LabelColor(s.label)));
    }
}

}  // namespace

void DrawContactFigure(const anim::CharacterRig& rig, const synthesis::SynthesisResult& motion,
                       const std::string& title, const std::filesystem::path& png,
                       report::FigureMode figures) {
    ContactSeries series = MeasureContacts(rig, motion);
    report::Panel panel;
    panel.title = title;
    panel.xlabel = "time (s)";
    panel.ylabel = "height above the floor (m)";
    AddContactSeries(series, motion, panel);
    report::Figure fig;
    fig.width_px = 1200;
    fig.height_px = 420;
    fig.panels.push_back(std::move(panel));
    report::RenderFigure(fig, png, figures);
}

}  // namespace mocapnav::scenario
