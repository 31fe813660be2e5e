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
crowd::BodyTrack TrackOf(const synthesis::MotionLibrary& lib, const std::string& name,
                         const synthesis::SynthesisResult& motion, int first_frame) {
    const std::vector<anim::BodyCapsule> capsules = anim::BodyCapsules(lib.rig);
    const Eigen::Affine3d to_scene = lib.rig.SceneFromFile();
    crowd::BodyTrack track{name, {}, first_frame};
    Eigen::Matrix3Xd joints;
    for (const synthesis::SynthFrame& f : motion.frames) {
        anim::PoseJointPositions(*lib.rig.skeleton, f.pose, joints);
        std::vector<crowd::Capsule>& pose = track.poses.emplace_back();
        for (const anim::BodyCapsule& c : capsules)
            pose.push_back(
                {to_scene * joints.col(c.from), to_scene * joints.col(c.to), c.radius_m});
    }
    return track;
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
        } catch (const core::InputError& e) {
            out.status = core::ScenarioStatus::kFailed;
            out.error = e.what();
        }
    });
}

void CheckBodies(const SharedResources& shared, double fps, bool leave, CrowdResult& r) {
    std::vector<crowd::BodyTrack> tracks;
    for (size_t i = 0; i < r.characters.size(); ++i) {
        const ScenarioResult& c = r.characters[i];
        if (c.motion.frames.empty()) continue;
        const int first = static_cast<int>(std::lround(r.plan.agents[i].depart_s * fps));
        tracks.push_back(TrackOf(*shared.library, r.plan.agents[i].name, c.motion, first));
        tracks.back().leaves = leave;
        r.frames = std::max(r.frames, first + static_cast<int>(c.motion.frames.size()));
    }
    r.separation = crowd::CheckSeparation(tracks, r.frames, r.margin_m);
    // The report's pair indices name characters of the scene, not of the tracks.
    const auto scene_index = [&](int t) {
        if (t < 0) return t;
        for (size_t i = 0; i < r.plan.agents.size(); ++i)
            if (r.plan.agents[i].name == tracks[static_cast<size_t>(t)].name)
                return static_cast<int>(i);
        return -1;
    };
    r.separation.a = scene_index(r.separation.a);
    r.separation.b = scene_index(r.separation.b);
    for (auto& run : r.separation.under_margin) {
        run.a = scene_index(run.a);
        run.b = scene_index(run.b);
    }
}

nlohmann::json CharacterJson(const crowd::AgentPlan& a, const ScenarioResult& c, double fps) {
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
              {"first_frame", static_cast<int>(std::lround(a.depart_s * fps))},
              {"frames", c.motion.frames.size()},
              {"labels", c.labels()},
              {"motion_status", core::ScenarioStatusName(c.status)}});
    if (!c.error.empty()) j["motion_error"] = c.error;
    if (c.synthesis_metrics.contains("quality")) j["quality"] = c.synthesis_metrics["quality"];
    return j;
}

}  // namespace

nlohmann::json CrowdResult::Json(const scene::Scene& scene) const {
    nlohmann::json list = nlohmann::json::array();
    const double fps = characters.empty() || characters.front().motion.fps <= 0
                           ? 30.0
                           : characters.front().motion.fps;
    double arrive_sum = 0, ratio_sum = 0;
    for (size_t i = 0; i < plan.agents.size(); ++i) {
        list.push_back(CharacterJson(plan.agents[i], characters[i], fps));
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
        CheckBodies(shared, settings.synthesis.fps, scene.arrivals_leave, r);
        r.separation_s = watch.Elapsed();
    }
    core::WriteFileAtomic(dir / "crowd.json", r.Json(scene).dump(2) + "\n");
    return r;
}

}  // namespace mocapnav::scenario
