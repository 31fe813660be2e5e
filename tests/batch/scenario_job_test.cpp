// The job line: a scenario's whole spec travels from the batch to a worker in it, so what the
// worker runs is what the batch file said, field for field.

#include <gtest/gtest.h>

#include "batch/scenario_job.h"
#include "core/error.h"

namespace mocapnav::batch {
namespace {

// A spec with every field away from its default, and strings a shell or JSON would mangle.
ScenarioSpec Unusual() {
    ScenarioSpec s;
    s.name = "walls-0042";
    s.scene_file = "/tmp/a folder/it's \"here\"/walls-0042.yaml";
    s.seed = 1234567890123;
    s.skeleton = "/tmp/rigs/mixamo ybot.bvh";
    scenario::RenderOptions& r = s.render;
    r.camera = "side";
    r.size = std::array<int, 2>{321, 123};
    r.spp = 7;
    r.first = 3;
    r.last = 99;
    r.frame_step = 2;
    r.variance = true;
    r.denoise = true;
    r.frames = false;
    r.video = false;
    r.format = "exr";
    r.strobe = 5;
    r.contact_sheets = false;
    r.overlays = {"timeline", "name"};
    r.roadmap = true;
    r.boxes = true;
    r.color = "side";
    r.sun_angle_deg = 1.0 / 3.0;
    r.seed = 18446744073709551615ull;
    r.embree_isa = "avx2";
    r.render_mode = "full";
    return s;
}

TEST(WorkerJobLine, CarriesEveryFieldOfTheSpec) {
    const WorkerJobSpec sent{Unusual(), 9876, "0123456789abcdef", 3};
    const std::string line = WorkerJobLine(sent);
    EXPECT_EQ(line.find('\n'), std::string::npos) << "one line on the worker's stdin";
    const WorkerJobSpec got = ParseWorkerJobLine(line);
    EXPECT_EQ(got.index, 9876);
    EXPECT_EQ(got.fingerprint, "0123456789abcdef");
    EXPECT_EQ(got.threads, 3);
    const ScenarioSpec& a = sent.spec;
    const ScenarioSpec& b = got.spec;
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.scene_file, a.scene_file);
    EXPECT_EQ(b.seed, a.seed);
    EXPECT_EQ(b.skeleton, a.skeleton);
    const scenario::RenderOptions &x = a.render, &y = b.render;
    EXPECT_EQ(y.camera, x.camera);
    EXPECT_EQ(y.size, x.size);
    EXPECT_EQ(y.spp, x.spp);
    EXPECT_EQ(y.first, x.first);
    EXPECT_EQ(y.last, x.last);
    EXPECT_EQ(y.frame_step, x.frame_step);
    EXPECT_EQ(y.variance, x.variance);
    EXPECT_EQ(y.denoise, x.denoise);
    EXPECT_EQ(y.frames, x.frames);
    EXPECT_EQ(y.video, x.video);
    EXPECT_EQ(y.format, x.format);
    EXPECT_EQ(y.strobe, x.strobe);
    EXPECT_EQ(y.contact_sheets, x.contact_sheets);
    EXPECT_EQ(y.overlays, x.overlays);
    EXPECT_EQ(y.roadmap, x.roadmap);
    EXPECT_EQ(y.boxes, x.boxes);
    EXPECT_EQ(y.color, x.color);
    EXPECT_EQ(y.sun_angle_deg, x.sun_angle_deg) << "a double comes back to the bit";
    EXPECT_EQ(y.seed, x.seed);
    EXPECT_EQ(y.embree_isa, x.embree_isa);
    EXPECT_EQ(y.render_mode, x.render_mode);
}

TEST(WorkerJobLine, CarriesOnlyWhatDiffersFromTheDefaults) {
    ScenarioSpec generated;
    generated.name = "walls-0042";
    generated.scene_file = "/tmp/scenes/walls-0042.yaml";
    const std::string line = WorkerJobLine({generated, 42, "0123456789abcdef", 1});
    EXPECT_EQ(line,
              "run 42 0123456789abcdef 1 "
              "{\"name\":\"walls-0042\",\"scene_file\":\"/tmp/scenes/walls-0042.yaml\"}");
    EXPECT_EQ(ParseWorkerJobLine(line).spec.scene_file, generated.scene_file);
}

TEST(WorkerJobLine, AbsentOptionalsStayAbsent) {
    const WorkerJobSpec got = ParseWorkerJobLine(WorkerJobLine({ScenarioSpec{}, 0, "f", 1}));
    EXPECT_FALSE(got.spec.seed);
    EXPECT_FALSE(got.spec.render.camera);
    EXPECT_FALSE(got.spec.render.size);
    EXPECT_FALSE(got.spec.render.spp);
    EXPECT_FALSE(got.spec.render.seed);
    EXPECT_EQ(got.spec.render.format, "png") << "defaults come through as defaults";
}

TEST(WorkerJobLine, RefusesALineTheBatchCannotHaveWritten) {
    const std::string good = WorkerJobLine({Unusual(), 1, "f", 1});
    for (const std::string& bad :
         {std::string("run 1 f 1"), std::string("walk 1 f 1 {}"), std::string("run x f 1 {}"),
          good.substr(0, good.size() - 5), std::string("run 1 f 1 {\"name\": 3}"),
          std::string("run 1 f 1 [1]")}) {
        EXPECT_THROW(ParseWorkerJobLine(bad), core::InternalError) << bad;
    }
}

}  // namespace
}  // namespace mocapnav::batch
