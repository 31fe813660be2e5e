// Many characters end to end: planned together, synthesized each, their whole bodies checked.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include "core/atomic_file.h"
#include "render/image.h"
#include "scenario/crowd_render.h"
#include "scenario/crowd_scenario.h"
#include "scenario/plan_step.h"
#include "scenegen/scene_families.h"
#include "support/test_data.h"

namespace mocapnav::scenario {
namespace {

const SharedResources& CrowdShared() {
    static const std::unique_ptr<SharedResources> shared = [] {
        DataOptions data;
        data.mocap = testing::SharedCmuDir().string();
        return BuildSharedResources(data, motiondb::DatabaseConfig{});
    }();
    return *shared;
}

// A 16-character crowd family scene (the 100-character one is the CLI's and the closing
// note's to time), written and read as a user's would be.
scene::Scene SmallCrowd() {
    const auto dir = testing::ScratchDir("crowd_scene");
    scenegen::WriteFamily(
        scenegen::GenerateFamily("crowd", 1, 4, CrowdShared().character.box_model, 16), "crowd",
        dir);
    return scene::LoadScene(dir / "crowd-0000.yaml");
}

nlohmann::json WithoutTimes(nlohmann::json j) {
    j.erase("times_s");
    return j;
}

TEST(CrowdScenario, EveryCharacterArrivesAndNoTwoBodiesMeet) {
    MOCAPNAV_NEED_SHARED_DATA();
    const scene::Scene scene = SmallCrowd();
    const auto dir = testing::ScratchDir("crowd_run");
    const CrowdResult r = RunCrowdScenario(CrowdShared(), scene, ScenarioSettingsFrom(scene), dir);
    EXPECT_EQ(r.plan.solved(), 16);
    EXPECT_TRUE(r.separation.under_margin.empty())
        << r.separation.min_m << " m at frame " << r.separation.frame;
    EXPECT_GE(r.separation.min_m, r.margin_m);
    EXPECT_GT(r.separation.pairs_measured, 0);  // they did come near one another
    for (size_t i = 0; i < r.characters.size(); ++i) {
        const ScenarioResult& c = r.characters[i];
        EXPECT_EQ(c.status, core::ScenarioStatus::kOk)
            << scene.characters[i].name << ": " << c.error;
        EXPECT_FALSE(c.motion.frames.empty());
        // Its motion lasts as long as its timed path.
        const crowd::AgentPlan& a = r.plan.agents[i];
        EXPECT_NEAR(c.motion.frames.size() / 30.0, a.arrive_s - a.depart_s, 0.1) << a.name;
        EXPECT_TRUE(std::filesystem::exists(dir / "characters" / a.name / "motion.bvh"));
    }
    const nlohmann::json j = nlohmann::json::parse(core::ReadFile(dir / "crowd.json"));
    EXPECT_EQ(j["totals"]["solved"], 16);
    EXPECT_EQ(j["separation"]["collisions"], 0);
    EXPECT_LE(j["totals"]["mean_path_length_ratio"].get<double>(), 1.3);

    // The same crowd on one thread: the same plans and motions.
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const auto again_dir = testing::ScratchDir("crowd_run_1thread");
    const CrowdResult again =
        RunCrowdScenario(CrowdShared(), scene, ScenarioSettingsFrom(scene), again_dir);
    EXPECT_EQ(WithoutTimes(again.Json(scene)), WithoutTimes(r.Json(scene)));
    EXPECT_EQ(core::ReadFile(again_dir / "characters" / "c005" / "motion.bvh"),
              core::ReadFile(dir / "characters" / "c005" / "motion.bvh"));
}

TEST(CrowdScenario, RendersEveryCharacterInOneSequence) {
    MOCAPNAV_NEED_SHARED_DATA();
    const scene::Scene scene = SmallCrowd();
    const auto dir = testing::ScratchDir("crowd_render");
    ScenarioSettings settings = ScenarioSettingsFrom(scene);
    settings.render = false;
    const CrowdResult r = RunCrowdScenario(CrowdShared(), scene, settings, dir);
    RenderOptions o;
    o.camera = "top";
    o.size = std::array<int, 2>{160, 90};
    o.spp = 1;
    o.first = 30;
    o.last = 35;
    o.video = false;
    o.strobe = 0;
    const render::SequenceReport report = RenderCrowd(CrowdShared(), scene, r, o, dir);
    EXPECT_EQ(report.frames, 6);
    EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_00030.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "closest.png"));
    EXPECT_EQ(report.body["characters"], 16);
    // At frame 30 every character is on the floor (none has arrived): the moving shapes are
    // sixteen mannequins' worth.
    EXPECT_GT(report.views.front().silhouette_rays, 0);

    // With the name overlay, the characters' names are drawn over them: the frame changes
    // there and nowhere near its corners but the top left (the scene's name).
    o.overlays = {"name"};
    o.last = 30;
    o.contact_sheets = false;
    const auto named = testing::ScratchDir("crowd_render_named");
    RenderCrowd(CrowdShared(), scene, r, o, named);
    int w = 0, h = 0, w2 = 0, h2 = 0;
    const auto plain = render::ReadImage8(dir / "frames" / "frame_00030.png", w, h);
    const auto tagged = render::ReadImage8(named / "frames" / "frame_00030.png", w2, h2);
    ASSERT_EQ(plain.size(), tagged.size());
    int changed_below_title = 0;
    for (int y = h / 5; y < h; ++y)
        for (int x = 0; x < w; ++x)
            changed_below_title += plain[static_cast<size_t>(3 * (y * w + x))] !=
                                   tagged[static_cast<size_t>(3 * (y * w + x))];
    EXPECT_GT(changed_below_title, 20);
}

}  // namespace
}  // namespace mocapnav::scenario
