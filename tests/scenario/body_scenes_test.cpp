// The skinned body over the paper's four scenes, synthesized on the default data: closed and
// 2-manifold, its volume within 5% of the bind pose's in every frame, and its lowest point at
// most 1 cm under the floor (the beyond scenes' are checked with the crawl, crawl_scenes_test).

#include <gtest/gtest.h>

#include "body/body_checks.h"
#include "body/skinned_body.h"
#include "core/build_info.h"
#include "motiondb/database_config.h"
#include "scenario/scenario.h"
#include "support/test_data.h"

namespace mocapnav::scenario {
namespace {

const SharedResources& DefaultShared() {
    static const std::unique_ptr<SharedResources> shared = [] {
        DataOptions data;
        data.mocap = testing::SharedCmuDir().string();
        return BuildSharedResources(data, motiondb::DatabaseConfig{});
    }();
    return *shared;
}

class PaperScene : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperScene, TheSkinnedBodyKeepsItsVolumeAndStaysOutOfTheFloor) {
    MOCAPNAV_NEED_SHARED_DATA();
    const std::string name = GetParam();
    const scene::Scene scene = scene::LoadScene(core::SourceDir() / "scenes" / (name + ".yaml"));
    ScenarioSettings settings;
    settings.render = false;
    const ScenarioResult r =
        RunScenario(DefaultShared(), scene, settings, testing::ScratchDir("body_" + name));
    ASSERT_EQ(r.status, core::ScenarioStatus::kOk) << r.error;
    const synthesis::MotionLibrary& lib = *DefaultShared().library;
    const mocap::Clip motion =
        mocap::ClipFromDocument(synthesis::ToBvh(lib, r.motion), name, lib.rig.unit_to_m);
    const body::SkinnedBody body =
        body::SkinnedBody::Of(motion, mocap::MapBodyParts(*motion.skeleton, name));
    EXPECT_TRUE(body::CheckTopology(body.mesh().triangles).closed_manifold());
    const body::BodyMotionCheck check = body::CheckBodyMotion(body, motion);
    EXPECT_EQ(check.frames, motion.num_frames());
    EXPECT_LE(check.volume_deviation_max, 0.05);
    EXPECT_GE(check.lowest_point_m, -0.01)
        << check.lowest_part << " at frame " << check.lowest_frame;
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperScene,
                         ::testing::Values("walk-around", "walk-jump-walk", "walk-bend-walk",
                                           "composite"),
                         [](const auto& p) {
                             std::string n = p.param;
                             for (char& c : n) c = c == '-' ? '_' : c;
                             return n;
                         });

}  // namespace
}  // namespace mocapnav::scenario
