// The planner on the paper's four scenes and on constructed failure cases.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <thread>

#include <ompl/base/ScopedState.h>

#include "core/atomic_file.h"
#include "core/build_info.h"
#include "core/error.h"
#include "core/rng.h"
#include "planner/planner.h"
#include "scene/scene.h"
#include "support/test_data.h"

namespace mocapnav::planner {
namespace {
namespace fs = std::filesystem;

const BoxModelParams& Params() {
    static const BoxModelParams p =
        BoxModelParams::FromPointHeights({0.12, 0.48, 0.97, 1.21, 1.38}, 1.57);
    return p;
}

scene::Scene PaperScene(const std::string& name) {
    return scene::LoadScene(core::SourceDir() / "scenes" / (name + ".yaml"));
}

PlannerSettings Settings(const scene::Scene& s) {
    PlannerSettings p;
    p.seed = s.seed;
    return p;
}

PlanResult PlanScene(const scene::Scene& s, PlannerSettings settings) {
    Planner planner(s, Params(), settings);
    return planner.Plan({s.start.x, s.start.y, s.start.heading_rad},
                        {s.goal.x, s.goal.y, s.goal.heading_rad});
}

// The behaviour hints along the path with runs collapsed: walk, jump, walk, ...
std::vector<std::string> HintSequence(const PlanResult& r) {
    std::vector<std::string> seq;
    for (const PathSample& s : r.samples) {
        const std::string h(HeightHintName(s.hint));
        if (seq.empty() || seq.back() != h) seq.push_back(h);
    }
    return seq;
}

void ExpectDenselyFree(const scene::Scene& s, const PlanResult& r) {
    const CollisionWorld world(s);
    const BoxModelChecker checker(world, Params());
    EXPECT_LT(FirstCollision(checker, r.samples, 0.005), 0.0) << s.name;
    for (const PathSample& p : r.samples)
        EXPECT_TRUE(ChainConsistent(Params(), p.heights)) << s.name << " at " << p.s_m;
}

TEST(PaperScenes, WalkAroundKeepsItsHeightAndPassesBesideTheBox) {
    const scene::Scene s = PaperScene("walk-around");
    const PlanResult r = PlanScene(s, Settings(s));
    ASSERT_TRUE(r.solved()) << r.reason;
    EXPECT_EQ(HintSequence(r), std::vector<std::string>{"walk"});
    const BoxHeights n = Params().Neutral();
    bool passed = false;
    for (const PathSample& p : r.samples) {
        for (int b = 0; b < kNumBoxes; ++b)
            EXPECT_NEAR(p.heights[static_cast<size_t>(b)], n[static_cast<size_t>(b)], 1e-9);
        if (std::abs(p.position.x()) < 0.5) {
            passed = true;
            EXPECT_GT(std::abs(p.position.y()), 0.8) << "inside the box's footprint";
        }
    }
    EXPECT_TRUE(passed);
    ExpectDenselyFree(s, r);
}

TEST(PaperScenes, WalkJumpWalkRaisesTheBoxesOverTheWall) {
    const scene::Scene s = PaperScene("walk-jump-walk");
    const PlanResult r = PlanScene(s, Settings(s));
    ASSERT_TRUE(r.solved()) << r.reason;
    EXPECT_EQ(HintSequence(r), (std::vector<std::string>{"walk", "jump", "walk"}));
    EXPECT_LT(r.samples.front().position.x(), -3.9);
    EXPECT_GT(r.samples.back().position.x(), 3.9);
    for (const PathSample& p : r.samples) {
        if (std::abs(p.position.x()) < 0.1) {
            EXPECT_GE(Params().Bottom(0, p.heights[0]), 0.25 - 1e-6);  // over the wall top
        }
    }
    ExpectDenselyFree(s, r);
}

TEST(PaperScenes, WalkBendWalkLowersTheBoxesUnderTheBeam) {
    const scene::Scene s = PaperScene("walk-bend-walk");
    const PlanResult r = PlanScene(s, Settings(s));
    ASSERT_TRUE(r.solved()) << r.reason;
    EXPECT_EQ(HintSequence(r), (std::vector<std::string>{"walk", "bend", "walk"}));
    for (const PathSample& p : r.samples) {
        if (std::abs(p.position.x()) < 0.15) {
            EXPECT_LE(Params().Top(4, p.heights[4]), 1.15 + 1e-6);  // head under the beam
        }
        EXPECT_NEAR(p.heights[0], Params().boxes[0].neutral_m, 1e-9);  // feet stay down
    }
    ExpectDenselyFree(s, r);
}

TEST(PaperScenes, CompositeHasItsThreeEventsInOrder) {
    const scene::Scene s = PaperScene("composite");
    const PlanResult r = PlanScene(s, Settings(s));
    ASSERT_TRUE(r.solved()) << r.reason;
    EXPECT_EQ(HintSequence(r),
              (std::vector<std::string>{"walk", "jump", "walk", "bend", "walk", "jump", "walk"}));
    ExpectDenselyFree(s, r);
}

TEST(PaperScenes, Prm2dMustWalkAroundAndCannotCrossAWall) {
    const scene::Scene around = PaperScene("walk-around");
    PlannerSettings settings = Settings(around);
    settings.kind = PlannerKind::kPrm2d;
    EXPECT_TRUE(PlanScene(around, settings).solved());
    const scene::Scene wall = PaperScene("walk-jump-walk");
    settings = Settings(wall);
    settings.kind = PlannerKind::kPrm2d;
    EXPECT_EQ(PlanScene(wall, settings).status, PlanStatus::kNoConnection);
}

TEST(PaperScenes, TableMeshFromVtkIsPassedUnder) {
    const scene::Scene s = PaperScene("table-mesh");
    ASSERT_EQ(s.obstacles.size(), 1u);
    EXPECT_EQ(s.obstacles[0].kind, scene::Obstacle::Kind::kMesh);
    const PlanResult r = PlanScene(s, Settings(s));
    ASSERT_TRUE(r.solved()) << r.reason;
    EXPECT_EQ(HintSequence(r), (std::vector<std::string>{"walk", "bend", "walk"}));
    ExpectDenselyFree(s, r);
}

// ---- failures are statuses ----------------------------------------------------------

scene::Scene FromText(const std::string& name, const std::string& yaml) {
    const fs::path dir = mocapnav::testing::ScratchDir("planner_" + name);
    core::WriteFileAtomic(dir / "scene.yaml", yaml);
    return scene::LoadScene(dir / "scene.yaml");
}

TEST(PlannerFailures, WalledInGoalHasNoConnection) {
    const scene::Scene s = FromText("walled", R"(
floor: {min: [-5, -3], max: [5, 3]}
start: {x: -4, y: 0, heading_deg: 0}
goal: {x: 3, y: 0, heading_deg: 0}
obstacles:
  - box: {center: [3, 1, 1], size: [2.2, 0.2, 2]}
  - box: {center: [3, -1, 1], size: [2.2, 0.2, 2]}
  - box: {center: [2, 0, 1], size: [0.2, 2.2, 2]}
  - box: {center: [4, 0, 1], size: [0.2, 2.2, 2]}
)");
    const PlanResult r = PlanScene(s, Settings(s));
    EXPECT_EQ(r.status, PlanStatus::kNoConnection);
    EXPECT_FALSE(r.reason.empty());
    EXPECT_TRUE(r.samples.empty());
}

// A generated maze (`scenes generate --family all --count 20 --seed 11`, mazes-0001) whose way
// through is a passage the 250-milestone roadmap misses: the query grows the roadmap (250 ->
// 500 -> 1000 -> 2000 milestones) until it connects, as a PRM does that keeps sampling until a
// query is answered.
TEST(PlannerGrowth, AQueryWithNoConnectionGrowsTheRoadmapUntilItConnects) {
    const scene::Scene s = FromText("maze", R"(
floor: {min: [-5.000, -3.000], max: [5.000, 3.000]}
start: {x: -4.200, y: 0.779, heading_deg: -9.50}
goal:  {x: 4.200, y: -0.627, heading_deg: -9.50}
obstacles:
  - box: {center: [0.525, -0.260, 1.000], size: [0.770, 1.166, 2.000], yaw_deg: 47.87}
  - box: {center: [1.379, -1.609, 1.000], size: [0.412, 1.190, 2.000], yaw_deg: 2.05}
  - box: {center: [1.631, -0.757, 1.000], size: [0.570, 1.199, 2.000], yaw_deg: 64.58}
  - box: {center: [1.227, 0.808, 1.000], size: [0.717, 0.695, 2.000], yaw_deg: 48.86}
  - box: {center: [1.627, 0.414, 1.000], size: [0.896, 1.107, 2.000], yaw_deg: 58.49}
  - box: {center: [-1.468, 2.171, 1.000], size: [0.810, 0.773, 2.000], yaw_deg: 11.51}
  - box: {center: [-0.345, 0.856, 1.000], size: [0.612, 0.523, 2.000], yaw_deg: 71.78}
  - box: {center: [0.175, 1.879, 1.000], size: [0.641, 1.065, 2.000], yaw_deg: 11.75}
seed: 494732
)");
    PlannerSettings settings = Settings(s);
    settings.grow_factor = 1;
    const PlanResult fixed = PlanScene(s, settings);
    EXPECT_EQ(fixed.status, PlanStatus::kNoConnection);
    EXPECT_EQ(fixed.grown_from_milestones, 0);
    const PlanResult grown = PlanScene(s, Settings(s));
    ASSERT_TRUE(grown.solved()) << grown.reason;
    EXPECT_EQ(grown.grown_from_milestones, 250);
    EXPECT_GT(grown.learning.milestones, 250);
    EXPECT_LE(grown.learning.milestones, 250 * 16);
    ExpectDenselyFree(s, grown);
}

TEST(PlannerFailures, BlockedStartAndGoalAreNamed) {
    const std::string base =
        "floor: {min: [-5, -3], max: [5, 3]}\nobstacles:\n  - box: {center: [0, 0, 1], size: [1, "
        "1, 2]}\n";
    const scene::Scene a =
        FromText("start_blocked", base + "start: {x: 0, y: 0}\ngoal: {x: 4, y: 0}\n");
    EXPECT_EQ(PlanScene(a, Settings(a)).status, PlanStatus::kStartBlocked);
    const scene::Scene b =
        FromText("goal_blocked", base + "start: {x: -4, y: 0}\ngoal: {x: 0, y: 0.2}\n");
    EXPECT_EQ(PlanScene(b, Settings(b)).status, PlanStatus::kGoalBlocked);
    const scene::Scene c =
        FromText("goal_outside", base + "start: {x: -4, y: 0}\ngoal: {x: 9, y: 0}\n");
    EXPECT_EQ(PlanScene(c, Settings(c)).status, PlanStatus::kGoalBlocked);
}

// ---- determinism and the multiple-query roadmap ----------------------------------------

// A hash of every sample's position and heights (bit for bit).
std::uint64_t Fingerprint(const PlanResult& r) {
    std::string s;
    for (const PathSample& p : r.samples) {
        s.append(reinterpret_cast<const char*>(&p.position), sizeof(p.position));
        s.append(reinterpret_cast<const char*>(p.heights.data()), sizeof(p.heights));
    }
    return core::HashString(s) ^ r.samples.size();
}

std::uint64_t Fingerprint(const Roadmap& m) {
    std::string s;
    for (const Milestone& ms : m.milestones)
        s.append(reinterpret_cast<const char*>(&ms), sizeof(ms));
    for (const RoadmapEdge& e : m.edges) s.append(reinterpret_cast<const char*>(&e), sizeof(e));
    return core::HashString(s);
}

TEST(PlannerDeterminism, SameSeedGivesTheSameRoadmapAndPathOnOneOrTwoThreads) {
    for (const char* name : {"walk-around", "composite"}) {
        const scene::Scene s = PaperScene(name);
        auto run = [&](std::uint64_t seed, std::uint64_t& map, std::uint64_t& path) {
            PlannerSettings settings = Settings(s);
            settings.seed = seed;
            settings.plain_sight = false;  // the roadmap is compared, in plain sight or not
            Planner planner(s, Params(), settings);
            path = Fingerprint(planner.Plan({s.start.x, s.start.y, s.start.heading_rad},
                                            {s.goal.x, s.goal.y, s.goal.heading_rad}));
            map = Fingerprint(planner.roadmap());
        };
        std::uint64_t map0 = 0, path0 = 0, map1 = 0, path1 = 0, map2 = 0, path2 = 0;
        run(s.seed, map0, path0);                           // alone
        std::thread t1([&] { run(s.seed, map1, path1); });  // two at once
        std::thread t2([&] { run(s.seed, map2, path2); });
        t1.join();
        t2.join();
        EXPECT_EQ(map0, map1) << name;
        EXPECT_EQ(map0, map2) << name;
        EXPECT_EQ(path0, path1) << name;
        EXPECT_EQ(path0, path2) << name;
        std::uint64_t map3 = 0, path3 = 0;
        run(s.seed + 1, map3, path3);
        EXPECT_NE(map0, map3) << name;  // the seed matters
    }
}

TEST(PlannerRoadmap, SecondQueryOnASavedRoadmapDoesNotRebuildIt) {
    const scene::Scene s = PaperScene("walk-around");
    const fs::path file = mocapnav::testing::ScratchDir("roadmap") / "walk-around.roadmap";
    Planner first(s, Params(), Settings(s));
    const PlanResult r1 = first.Plan({s.start.x, s.start.y, 0}, {s.goal.x, s.goal.y, 0});
    first.roadmap().Save(file);
    Planner second(s, Params(), Settings(s));
    second.LoadRoadmap(file);
    const PlanResult r2 = second.Plan({s.start.x, s.start.y, 0}, {s.goal.x, s.goal.y, 0});
    EXPECT_TRUE(r2.roadmap_loaded);
    EXPECT_EQ(second.context().sampler_stats().attempts.load(), 0);  // nothing was sampled
    EXPECT_EQ(second.roadmap().milestones.size(), first.roadmap().milestones.size());
    EXPECT_EQ(Fingerprint(r1), Fingerprint(r2));
    EXPECT_EQ(Fingerprint(first.roadmap()), Fingerprint(second.roadmap()));
    // Another query on the same roadmap, other start and goal.
    const PlanResult r3 = second.Plan({-4, 2, 0}, {4, -2, 0});
    EXPECT_TRUE(r3.solved()) << r3.reason;
    EXPECT_EQ(second.context().sampler_stats().attempts.load(), 0);
}

TEST(PlannerRoadmap, RoadmapOfAnotherSceneOrACorruptFileIsRejected) {
    const scene::Scene s = PaperScene("walk-around"), other = PaperScene("composite");
    const fs::path dir = mocapnav::testing::ScratchDir("roadmap_bad");
    Planner p(s, Params(), Settings(s));
    p.Learn().Save(dir / "a.roadmap");
    Planner q(other, Params(), Settings(other));
    EXPECT_THROW(q.LoadRoadmap(dir / "a.roadmap"), core::InputError);
    std::string bytes = core::ReadFile(dir / "a.roadmap");
    bytes[bytes.size() / 2] ^= 1;
    core::WriteFileAtomic(dir / "b.roadmap", bytes);
    EXPECT_THROW(Roadmap::Load(dir / "b.roadmap"), core::InputError);
    core::WriteFileAtomic(dir / "c.roadmap", bytes.substr(0, 100));
    EXPECT_THROW(Roadmap::Load(dir / "c.roadmap"), core::InputError);
}

// Damaged roadmap files: each refused with the file, the byte offset and what is wrong, and
// a count field that would need more bytes than the file holds is never allocated.
TEST(PlannerRoadmap, DamagedFilesNameTheByteOffset) {
    const scene::Scene s = PaperScene("walk-around");
    const fs::path dir = mocapnav::testing::ScratchDir("roadmap_damaged");
    Planner p(s, Params(), Settings(s));
    p.Learn().Save(dir / "good.roadmap");
    const std::string good = core::ReadFile(dir / "good.roadmap");
    auto expect_error = [&](const std::string& bytes, const std::string& phrase) {
        core::WriteFileAtomic(dir / "bad.roadmap", bytes);
        try {
            Roadmap::Load(dir / "bad.roadmap");
            ADD_FAILURE() << "accepted: " << phrase;
        } catch (const core::InputError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find(phrase), std::string::npos) << m;
            EXPECT_NE(m.find("bad.roadmap: byte "), std::string::npos) << m;
        }
    };
    EXPECT_NO_THROW(Roadmap::Load(dir / "good.roadmap"));
    expect_error(good.substr(0, 10), "cut short inside the format version");
    expect_error(good.substr(0, good.size() - 100), "cut short");
    expect_error(good + "trailing", "leave 8 bytes unread");
    std::string version = good;
    version[8] = 9;
    expect_error(version, "byte 8: mocapnav roadmap format version 9");
    std::string swapped = good;
    std::swap(swapped[8], swapped[11]);
    std::swap(swapped[9], swapped[10]);
    expect_error(swapped, "big-endian");
    // The milestone count sits after the tag, the version and the 8-byte fingerprint.
    std::string huge = good;
    for (size_t i = 20; i < 28; ++i) huge[i] = '\x40';
    expect_error(huge, "byte 20: milestone count");
    std::string flipped = good;
    flipped[good.size() / 2] ^= 1;
    expect_error(flipped, "checksum mismatch");
    expect_error("not a roadmap at all, just text", "byte 0: not a mocapnav roadmap");
}

TEST(BoxModelStateSpace, PassesOmplSanityChecks) {
    const scene::Scene s = PaperScene("walk-around");
    const PlanningContext c(s, Params(), Settings(s));
    // OMPL's default checks, minus "continued interpolation" (interpolating from a midpoint
    // continues the same curve): true of Dubins curves, not of Bezier local paths, whose
    // handles are rebuilt from each end state. Endpoints and symmetry are tested below.
    using ompl::base::StateSpace;
    unsigned flags = ~0u;
    flags &= ~StateSpace::STATESPACE_DISTANCE_BOUND;
    flags &= ~StateSpace::STATESPACE_TRIANGLE_INEQUALITY;
    flags &= ~StateSpace::STATESPACE_INTERPOLATION;
    try {
        c.space().sanityChecks(std::numeric_limits<double>::epsilon(),
                               static_cast<double>(std::numeric_limits<float>::epsilon()), flags);
    } catch (const std::exception& e) {
        FAIL() << e.what();
    }
    // Interpolation's ends are the states themselves.
    ompl::base::ScopedState<> a(c.si()), b(c.si()), m(c.si());
    BoxModelStateSpace::Set(a.get(), {-2, 0}, 0.2, Params().Neutral());
    BoxModelStateSpace::Set(b.get(), {1, 1}, 0.7, Params().Neutral());
    c.space().interpolate(a.get(), b.get(), 0.0, m.get());
    EXPECT_TRUE(c.space().equalStates(a.get(), m.get()));
    c.space().interpolate(a.get(), b.get(), 1.0, m.get());
    EXPECT_TRUE(c.space().equalStates(b.get(), m.get()));
    EXPECT_DOUBLE_EQ(c.space().distance(a.get(), b.get()), c.space().distance(b.get(), a.get()));
}

TEST(BezierLocalPath, LeavesAndArrivesAlongTheHeadingsAndIsSymmetric) {
    const LocalPathLimits limits;
    const BezierCurve c = LocalPath({0, 0}, 0.3, {2, 1}, 0.6, limits);
    EXPECT_NEAR(std::atan2(c.Direction(0).y(), c.Direction(0).x()), 0.3, 1e-9);
    EXPECT_NEAR(std::atan2(c.Direction(1).y(), c.Direction(1).x()), 0.6, 1e-9);
    const BezierCurve back = LocalPath({2, 1}, 0.6, {0, 0}, 0.3, limits);
    for (double t : {0.0, 0.25, 0.5, 1.0})
        EXPECT_TRUE(c.Point(t).isApprox(back.Point(1 - t), 1e-12));
    // A heading that points away is walked the other way along its line, still forwards.
    const BezierCurve flipped = LocalPath({0, 0}, 0.3 + M_PI, {2, 1}, 0.6, limits);
    EXPECT_TRUE(flipped.Point(0.5).isApprox(c.Point(0.5), 1e-12));
    EXPECT_NEAR(c.Length(), ArcLengthTable(c).length(), 1e-3);
}

}  // namespace
}  // namespace mocapnav::planner
