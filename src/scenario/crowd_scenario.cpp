#include "scenario/crowd_scenario.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "anim/body_capsules.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/stage.h"
#include "scenario/plan_step.h"

namespace mocapnav::scenario {
namespace {

// A character's whole body as capsules at every frame of its motion, in scene coordinates.
crowd::BodyTrack TrackOf(const std::vector<anim::BodyCapsule>& capsules, const std::string& name,
                         const mocap::JointPositions& joints, int first_frame) {
    crowd::BodyTrack track{name, {}, first_frame};
    for (int f = 0; f < joints.num_frames(); ++f) {
        std::vector<crowd::Capsule>& pose = track.poses.emplace_back();
        for (const anim::BodyCapsule& c : capsules)
            pose.push_back({joints.At(f, c.from), joints.At(f, c.to), c.radius_m});
    }
    return track;
}

// Every joint of every frame of a motion, in scene metres: the rig posed frame by frame (the
// positions motion.bvh gives, without writing it out and reading it back).
mocap::JointPositions SceneJoints(const anim::CharacterRig& rig,
                                  const synthesis::SynthesisResult& motion) {
    const int frames = static_cast<int>(motion.frames.size());
    mocap::JointPositions out(frames, rig.skeleton->num_joints());
    const Eigen::Affine3d to_scene = rig.SceneFromFile();
    Eigen::Matrix3Xd joints;
    for (int f = 0; f < frames; ++f) {
        anim::PoseJointPositions(*rig.skeleton, motion.frames[static_cast<size_t>(f)].pose, joints);
        out.Frame(f) = to_scene * joints;
    }
    return out;
}

// The character's own scene (its start and goal) and settings: the crowd's plan followed,
// nothing rendered or drawn.
struct CharacterRun {
    scene::Scene scene;
    ScenarioSettings settings;
};
CharacterRun CharacterRunOf(const scene::Scene& scene, const ScenarioSettings& base,
                            const scene::CharacterSpec& spec, const crowd::AgentPlan& plan) {
    CharacterRun run{scene, base};
    run.scene.characters.clear();
    run.scene.name = scene.name + "/" + spec.name;
    run.scene.start = spec.start;
    run.scene.goal = spec.goal;
    run.settings.plan = &plan.plan;
    run.settings.render = false;
    run.settings.figures = report::FigureMode::kNone;
    run.settings.roadmap.clear();
    if (!spec.skeleton.empty()) run.settings.skeleton = spec.skeleton;
    return run;
}

void SynthesizeCharacters(const SharedResources& shared, const scene::Scene& scene,
                          const ScenarioSettings& settings, const std::filesystem::path& dir,
                          CrowdResult& r) {
    const std::vector<scene::CharacterSpec> specs = crowd::CharactersOf(scene);
    r.characters.resize(specs.size());
    r.joints.resize(specs.size());
    tbb::parallel_for(size_t{0}, specs.size(), [&](size_t i) {
        const crowd::AgentPlan& plan = r.plan.agents[i];
        ScenarioResult& out = r.characters[i];
        if (!plan.solved()) {
            out.status = core::ScenarioStatus::kNoConnection;
            out.error = plan.reason;
            return;
        }
        const CharacterRun run = CharacterRunOf(scene, settings, specs[i], plan);
        const std::filesystem::path here = dir / "characters" / specs[i].name;
        std::filesystem::create_directories(here);
        try {
            out = RunScenario(shared, run.scene, run.settings, here);
            r.joints[i] = SceneJoints(shared.library->rig, out.motion);
        } catch (const core::InputError& e) {
            out.status = core::ScenarioStatus::kFailed;
            out.error = e.what();
        }
    });
}

void CheckBodies(const SharedResources& shared, bool leave, CrowdResult& r) {
    const std::vector<anim::BodyCapsule> capsules = anim::BodyCapsules(shared.library->rig);
    std::vector<crowd::BodyTrack> tracks;
    std::vector<int> character;  // of each track
    for (size_t i = 0; i < r.characters.size(); ++i) {
        if (r.joints[i].num_frames() == 0) continue;
        tracks.push_back(TrackOf(capsules, r.plan.agents[i].name, r.joints[i], r.FirstFrame(i)));
        tracks.back().leaves = leave;
        character.push_back(static_cast<int>(i));
        r.frames = std::max(r.frames, r.FirstFrame(i) + r.joints[i].num_frames());
    }
    r.separation = crowd::CheckSeparation(tracks, r.frames, r.margin_m);
    // The report's pair indices name characters of the scene, not tracks.
    const auto of = [&](int t) { return t < 0 ? t : character[static_cast<size_t>(t)]; };
    r.separation.a = of(r.separation.a);
    r.separation.b = of(r.separation.b);
    for (auto& run : r.separation.under_margin) {
        run.a = of(run.a);
        run.b = of(run.b);
    }
}

nlohmann::json CharacterJson(const crowd::AgentPlan& a, const ScenarioResult& c, int first_frame) {
    nlohmann::json j = {{"name", a.name},
                        {"status", crowd::AgentStatusName(a.status)},
                        {"priority", a.priority},
                        {"straight_m", a.straight_m}};
    if (!a.solved()) {
        j["reason"] = a.reason;
        return j;
    }
    const double length = a.plan.samples.back().s_m;
    j.update({{"depart_s", a.depart_s},
              {"speed_mps", a.speed_mps},
              {"arrive_s", a.arrive_s},
              {"path_length_m", length},
              {"path_length_ratio", a.straight_m > 0 ? length / a.straight_m : 1.0},
              {"first_frame", first_frame},
              {"frames", c.motion.frames.size()},
              {"labels", c.labels()},
              {"motion_status", core::ScenarioStatusName(c.status)}});
    if (!c.error.empty()) j["motion_error"] = c.error;
    if (c.synthesis_metrics.contains("quality")) j["quality"] = c.synthesis_metrics["quality"];
    return j;
}

}  // namespace

int CrowdResult::FirstFrame(size_t i) const {
    return static_cast<int>(std::lround(plan.agents[i].depart_s * fps));
}

nlohmann::json CrowdResult::Json(const scene::Scene& scene) const {
    nlohmann::json list = nlohmann::json::array();
    double arrive_sum = 0, ratio_sum = 0;
    for (size_t i = 0; i < plan.agents.size(); ++i) {
        list.push_back(CharacterJson(plan.agents[i], characters[i], FirstFrame(i)));
        if (!plan.agents[i].solved()) continue;
        arrive_sum += plan.agents[i].arrive_s;
        ratio_sum += list.back()["path_length_ratio"].get<double>();
    }
    const int solved = plan.solved();
    const auto name = [&](int i) {
        return i < 0 ? std::string() : plan.agents[static_cast<size_t>(i)].name;
    };
    nlohmann::json close = nlohmann::json::array();
    for (const auto& run : separation.under_margin)
        close.push_back({{"a", name(run.a)},
                         {"b", name(run.b)},
                         {"frames", {run.first_frame, run.last_frame}},
                         {"min_m", run.min_m}});
    return {{"scene", scene.name},
            {"characters", list},
            {"totals",
             {{"characters", plan.agents.size()},
              {"solved", solved},
              {"solved_share", plan.agents.empty() ? 0.0 : double(solved) / plan.agents.size()},
              {"orders_tried", plan.orders_tried},
              {"mean_time_to_goal_s", solved ? arrive_sum / solved : 0.0},
              {"mean_path_length_ratio", solved ? ratio_sum / solved : 0.0},
              {"min_centre_distance_m", plan.min_centre_distance_m},
              {"frames", frames}}},
            {"separation",
             {{"margin_m", margin_m},
              {"min_separation_m", separation.min_m},
              {"closest", {name(separation.a), name(separation.b)}},
              {"closest_frame", separation.frame},
              {"collisions", close.size()},
              {"under_margin", close}}},
            {"times_s",
             {{"roadmap", roadmap_s},
              {"planning", plan.seconds},
              {"synthesis", synthesis_s},
              {"separation", separation_s}}}};
}

CrowdResult RunCrowdScenario(const SharedResources& shared, const scene::Scene& scene,
                             const ScenarioSettings& settings, const std::filesystem::path& dir,
                             const crowd::CrowdSettings& crowd, double margin_m) {
    CrowdResult r;
    r.margin_m = margin_m;
    r.fps = settings.synthesis.fps;
    std::filesystem::create_directories(dir);
    planner::Planner planner(scene, shared.character.box_model,
                             PlannerSettingsFor(scene, settings));
    {
        const core::Stopwatch watch;
        planner.Learn();
        r.roadmap_s = watch.Elapsed();
    }
    r.plan = crowd::PlanCrowd(planner, scene, crowd);
    {
        const core::Stopwatch watch;
        SynthesizeCharacters(shared, scene, settings, dir, r);
        r.synthesis_s = watch.Elapsed();
    }
    {
        const core::Stopwatch watch;
        CheckBodies(shared, scene.arrivals_leave, r);
        r.separation_s = watch.Elapsed();
    }
    core::WriteFileAtomic(dir / "crowd.json", r.Json(scene).dump(2) + "\n");
    return r;
}

}  // namespace mocapnav::scenario
