#include "scene/scene.h"

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/build_info.h"
#include "core/error.h"
#include "scene/mesh_loader.h"
#include "support/test_data.h"

namespace mocapnav::scene {
namespace {
namespace fs = std::filesystem;

const char* kGood = R"(name: tiny
floor: {min: [-2, -1], max: [2, 1]}
start: {x: -1.5, y: 0, heading_deg: 0}
goal: {x: 1.5, y: 0, heading_deg: 90}
seed: 7
obstacles:
  - box: {center: [0, 0, 0.15], size: [0.2, 2.0, 0.3], yaw_deg: 0}
)";

fs::path Write(const std::string& name, const std::string& text) {
    const fs::path dir = testing::ScratchDir("scene_" + name);
    core::WriteFileAtomic(dir / "scene.yaml", text);
    return dir / "scene.yaml";
}

void ExpectError(const std::string& name, const std::string& text, int line,
                 const std::string& phrase) {
    try {
        LoadScene(Write(name, text));
        ADD_FAILURE() << name << ": accepted";
    } catch (const core::InputError& e) {
        EXPECT_EQ(e.where().line, line) << name << ": " << e.what();
        EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos)
            << name << ": " << e.what();
        EXPECT_NE(e.where().file.find("scene.yaml"), std::string::npos) << name;
    }
}

// ---- validity ------------------------------------------------------------------------

TEST(SceneFile, UnknownKeysNameTheirLineAndDottedPath) {
    std::string t = kGood;
    ExpectError("top", t + "colour: red\n", 8, "colour: unknown key");
    t = kGood;
    t.replace(t.find("yaw_deg"), 7, "yaw_dgr");
    ExpectError("nested", t, 7, "obstacles[0].box.yaw_dgr: unknown key");
    t = kGood;
    t.replace(t.find("heading_deg: 90"), 15, "heading: 90");
    ExpectError("pose", t, 4, "goal.heading: unknown key");
}

TEST(SceneFile, BadValuesAreErrorsWithTheirLocation) {
    std::string t = kGood;
    t.replace(t.find("[0.2, 2.0, 0.3]"), 15, "[0.2, -2.0, 0.3]");
    ExpectError("negative_size", t, 7, "obstacles[0].box.size: every size must be positive");
    t = kGood;
    t.replace(t.find("[0.2, 2.0, 0.3]"), 15, "[0.2, 2.0]");
    ExpectError("short_vector", t, 7, "expected 3 numbers, found 2");
    t = kGood;
    t.replace(t.find("x: -1.5"), 7, "x: left");
    ExpectError("not_a_number", t, 3, "start.x: expected a number, found 'left'");
    t = kGood;
    t.replace(t.find("max: [2, 1]"), 11, "max: [-3, 1]");
    ExpectError("floor", t, 2, "floor: max must exceed min");
    ExpectError("missing_goal", "start: {x: 0, y: 0}\n", 1, "missing key 'goal'");
    ExpectError("syntax", "start: {x: 0, y: 0\n", 2, "YAML syntax error");
    ExpectError("mesh_missing", std::string(kGood) + "  - mesh: {file: nowhere.obj}\n", 8,
                "mesh file not found");
    ExpectError("neither", std::string(kGood) + "  - {}\n", 8, "either 'box' or 'mesh'");
    // Render settings have the ranges the batch file and the command line have.
    ExpectError("render_size", std::string(kGood) + "render: {size: [4, 300]}\n", 8,
                "render.size[0]: '4' is not a whole number from 8 to 8192");
    ExpectError("render_spp", std::string(kGood) + "render: {spp: 0}\n", 8,
                "render.spp: '0' is not a whole number from 1 to 256");
    // Numbers that feed counts (frames, steps along a path) stay where those counts fit.
    ExpectError("render_fps", std::string(kGood) + "render: {fps: 1e300}\n", 8,
                "render.fps: 1e+300 is outside 1 to 1000");
    ExpectError("milestones", std::string(kGood) + "planner: {milestones: 3.5e9}\n", 8,
                "planner.milestones: '3.5e9' is not a whole number from 2 to 1000000");
    ExpectError("resolution", std::string(kGood) + "planner: {resolution_m: 1e-300}\n", 8,
                "planner.resolution_m: 1e-300 is outside 0.01 to 1");
    ExpectError("plain sight", std::string(kGood) + "planner: {plain_sight: sometimes}\n", 8,
                "planner.plain_sight");
    t = kGood;
    t.replace(t.find("x: -1.5"), 7, "x: -1.5e300");
    ExpectError("far_away", t, 3, "start.x: -1.5e+300 is outside -10000 to 10000");
    // No real scene is bigger than 10 km a side (a 2,000 km floor once planned without end).
    t = kGood;
    t.replace(t.find("x: -1.5"), 7, "x: 12000");
    ExpectError("beyond_10km", t, 3, "start.x: 12000 is outside -10000 to 10000");
    t = kGood;
    t.replace(t.find("{min: [-2, -1], max: [2, 1]}"), 28, "{min: [-6000, -1], max: [6000, 1]}");
    ExpectError("floor_side", t, 2, "floor: the floor is 12000 m a side; at most 10000 m");
    t = kGood;
    t.replace(t.find("seed: 7"), 7, "seed: 1e300");
    ExpectError("seed", t, 5, "seed: '1e300' is not a whole number of 0 or more");
}

TEST(SceneFile, MissingFileIsAnError) {
    EXPECT_THROW(LoadScene("/nonexistent/scene.yaml"), core::InputError);
}

// ---- behaviour -----------------------------------------------------------------------

TEST(SceneFile, ReadsAGoodScene) {
    const Scene s = LoadScene(Write("good", kGood));
    EXPECT_EQ(s.name, "tiny");
    EXPECT_EQ(s.seed, 7u);
    EXPECT_NEAR(s.goal.heading_rad, 3.14159265358979 / 2, 1e-12);
    ASSERT_EQ(s.obstacles.size(), 1u);
    EXPECT_EQ(s.obstacles[0].mesh.triangles.size(), 12u);
    EXPECT_EQ(s.obstacles[0].where.line, 7);
    EXPECT_NEAR(s.obstacles[0].mesh.Max().z(), 0.3, 1e-12);
}

TEST(SceneFile, ThePaperScenesLoad) {
    for (const char* name :
         {"walk-around", "walk-jump-walk", "walk-bend-walk", "composite", "table-mesh"}) {
        const Scene s = LoadScene(core::SourceDir() / "scenes" / (std::string(name) + ".yaml"));
        EXPECT_EQ(s.name, name);
        EXPECT_FALSE(s.obstacles.empty());
        EXPECT_FALSE(s.expected_behaviours.empty());
        // The paper's four learn their roadmap, for their timings to compare with the paper's.
        if (std::string(name) != "table-mesh") {
            EXPECT_EQ(s.planner.plain_sight, false) << name;
        }
    }
    EXPECT_FALSE(LoadScene(core::SourceDir() / "scenes" / "table-mesh.yaml")
                     .planner.plain_sight.has_value());
}

TEST(MeshLoader, ReadsObjStlAndPlyThroughVtk) {
    const fs::path dir = testing::ScratchDir("meshes");
    core::WriteFileAtomic(dir / "t.stl",
                          "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 "
                          "0\nvertex 0 1 0\nendloop\n"
                          "endfacet\nendsolid t\n");
    core::WriteFileAtomic(dir / "t.ply",
                          "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty "
                          "float y\nproperty float z\n"
                          "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 "
                          "0\n1 0 0\n1 1 0\n0 1 0\n"
                          "4 0 1 2 3\n");
    EXPECT_EQ(LoadMeshFile(dir / "t.stl").triangles.size(), 1u);
    EXPECT_EQ(LoadMeshFile(dir / "t.ply").triangles.size(), 2u);  // the quad is triangulated
    const TriangleMesh table = LoadMeshFile(core::SourceDir() / "scenes" / "meshes" / "table.obj");
    EXPECT_EQ(table.triangles.size(), 60u);  // 5 boxes of 6 quads
    EXPECT_NEAR(table.Max().z(), 1.2, 1e-4);
    core::WriteFileAtomic(dir / "bad.dae", "<collada/>");
    EXPECT_THROW(LoadMeshFile(dir / "bad.dae"), core::InputError);
    core::WriteFileAtomic(dir / "empty.obj", "# nothing\n");
    EXPECT_THROW(LoadMeshFile(dir / "empty.obj"), core::InputError);
    // A vertex that is not a number is refused, naming the file, the triangle and the vertex
    // (it was read, and its triangle silently missed by every test).
    core::WriteFileAtomic(dir / "nan.stl",
                          "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 "
                          "0\nvertex 0 1 0\nendloop\nendfacet\n"
                          "facet normal 0 0 1\nouter loop\nvertex nan 0 0\nvertex 1 0 "
                          "1\nvertex 0 1 1\nendloop\nendfacet\nendsolid t\n");
    try {
        LoadMeshFile(dir / "nan.stl");
        ADD_FAILURE() << "a NaN vertex was accepted";
    } catch (const core::InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("nan.stl"), std::string::npos) << what;
        EXPECT_NE(what.find("triangle 2 has a vertex that is not a finite number: (nan, 0, 0)"),
                  std::string::npos)
            << what;
    }
}

// ---- many characters -------------------------------------------------------------------

const char* kCrowd = R"(name: two
floor: {min: [-5, -3], max: [5, 3]}
characters:
  - {name: alice, start: {x: -4, y: 0}, goal: {x: 4, y: 0}, speed_mps: 1.0}
  - {name: bob, start: {x: 4, y: 1, heading_deg: 180}, goal: {x: -4, y: 1}, start_time_s: 2}
obstacles:
  - box: {center: [0, -2, 1], size: [1, 1, 2]}
arrivals: leave
)";

TEST(SceneFile, CharactersAreReadWithTheirSettings) {
    const Scene s = LoadScene(Write("crowd", kCrowd));
    ASSERT_EQ(s.characters.size(), 2u);
    EXPECT_EQ(s.characters[1].name, "bob");
    EXPECT_DOUBLE_EQ(s.characters[1].start_time_s, 2);
    EXPECT_DOUBLE_EQ(*s.characters[0].speed_mps, 1.0);
    EXPECT_FALSE(s.characters[1].speed_mps);
    EXPECT_NEAR(s.characters[1].start.heading_rad, 3.14159265, 1e-6);
    EXPECT_EQ(s.characters[1].where.line, 5);
    EXPECT_TRUE(s.arrivals_leave);
    EXPECT_DOUBLE_EQ(s.start.x, -4);  // the first character's, for what reads one
}

TEST(SceneFile, CharactersThatStandInSomethingAreErrorsNamingThem) {
    std::string t = kCrowd;
    t.replace(t.find("{x: 4, y: 1, heading_deg: 180}"), 30, "{x: -3.8, y: 0.2}");
    ExpectError("in_other", t, 5, "character 'bob' starts inside character 'alice' (0.28 m apart");
    t = kCrowd;
    t.replace(t.find("goal: {x: -4, y: 1}"), 19, "goal: {x: 0.2, y: -2.3}");
    ExpectError("in_box", t, 5, "character 'bob' ends inside the obstacle at");
    t = kCrowd;
    t.replace(t.find("name: bob"), 9, "name: alice");
    ExpectError("twice", t, 5, "a second character 'alice'");
    t = kCrowd;
    ExpectError("both", t + "start: {x: 0, y: 0}\n", 4, "either 'characters' or one 'start'");
    t = kCrowd;
    t.replace(t.find("leave"), 5, "vanish");
    ExpectError("arrivals", t, 8, "expected stay or leave");
    t = kCrowd;
    t.replace(t.find("start_time_s: 2"), 15, "start_time_s: -1");
    ExpectError("time", t, 5, "outside 0 to 3600");
}

}  // namespace
}  // namespace mocapnav::scene
