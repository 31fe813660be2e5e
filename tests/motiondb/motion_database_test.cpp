#include "motiondb/motion_database.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mocap/clip_library.h"
#include "motiondb/behaviour_classifier.h"
#include "motiondb/evaluation.h"
#include "support/test_data.h"

namespace mocapnav::motiondb {
namespace {

// ---- cutting rule on constructed series ----------------------------------------------

Eigen::MatrixXd Standing(int frames) {
    Eigen::MatrixXd h(kNumPoints, frames);
    const double base[kNumPoints] = {0.08, 0.5, 1.0, 1.3, 1.5};
    for (int p = 0; p < kNumPoints; ++p) h.row(p).setConstant(base[p]);
    return h;
}

TEST(CutClip, OneWindowPerJumpCentredOnItsFlight) {
    Eigen::MatrixXd h = Standing(1200);  // 10 s at 120 Hz
    for (int peak : {300, 800}) {
        for (int f = peak - 20; f <= peak + 20; ++f) h.col(f).array() += 0.4;
    }
    const auto w = CutClip(h, 120, "jump", CuttingRule{});
    ASSERT_EQ(w.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        EXPECT_NEAR(w[i].peak, i == 0 ? 300 : 800, 20);
        EXPECT_EQ(w[i].last - w[i].first + 1, 240);  // 2 s
        EXPECT_LE(w[i].first, w[i].peak);
        EXPECT_GE(w[i].last, w[i].peak);
    }
}

TEST(CutClip, BendNeedsTheFeetDownAndWalksGetOverlappingWindows) {
    Eigen::MatrixXd h = Standing(600);
    for (int f = 250; f < 330; ++f) {
        h(4, f) -= 0.6;  // head down ...
        h(3, f) -= 0.4;
    }
    EXPECT_EQ(CutClip(h, 120, "bend", CuttingRule{}).size(), 1u);
    for (int f = 250; f < 330; ++f) h(0, f) += 0.5;  // ... but with the feet up it is no bend
    const auto fallback = CutClip(h, 120, "bend", CuttingRule{});
    ASSERT_EQ(fallback.size(), 1u);  // falls back to the largest excursion
    const auto walks = CutClip(Standing(600), 120, "walk", CuttingRule{});
    ASSERT_EQ(walks.size(), 3u);
    EXPECT_EQ(walks[1].first - walks[0].first, 60);  // 0.5 s apart
    EXPECT_TRUE(CutClip(Standing(600), 120, "other", CuttingRule{}).empty());
}

// A run that turns round touching the floor (ACCAD c17): the windows over the touch are no
// examples of running, the ones clear of it are.
TEST(CutClip, AGaitWindowHasNoBendInIt) {
    Eigen::MatrixXd h = Standing(300);  // 10 s at 30 Hz
    for (int f = 140; f < 160; ++f) {
        h(4, f) -= 0.9;  // the head down to the floor, the feet on it
        h(3, f) -= 0.7;
    }
    CuttingRule rule;
    rule.max_locomotion_windows = 20;
    const auto w = CutClip(h, 30, "run", rule);
    ASSERT_FALSE(w.empty());
    for (const ExampleWindow& x : w) EXPECT_TRUE(x.last < 140 || x.first >= 160) << x.first;
    EXPECT_GT(w.back().first, 160);                      // it goes on past the touch
    for (int f = 140; f < 160; ++f) h(0, f) += 0.5;      // the feet up: a tuck, no bend
    EXPECT_EQ(CutClip(h, 30, "run", rule).size(), 17u);  // every 0.5 s, 2 s windows in 10 s
}

TEST(CutClip, ACrawlGivesWindowsOnlyWhereThePelvisIsOffTheFloor) {
    // 2 s lying flat (pelvis 0.11 m), 6 s crawling (pelvis 0.25 m), 2 s lying again, 30 Hz.
    Eigen::MatrixXd h(kNumPoints, 300);
    const double crawling[kNumPoints] = {0.10, 0.08, 0.25, 0.30, 0.30};
    for (int p = 0; p < kNumPoints; ++p) h.row(p).setConstant(crawling[p]);
    for (int f : {0, 1}) {
        for (int k = 0; k < 60; ++k) h(2, f == 0 ? k : 299 - k) = 0.11;
    }
    const auto w = CutClip(h, 30, "crawl", CuttingRule{});
    ASSERT_EQ(w.size(), 3u);  // at most three, as walks
    for (const ExampleWindow& x : w) {
        EXPECT_GE(x.first, 60);
        EXPECT_LT(x.last, 240);
    }
    h.row(2).setConstant(0.11);  // lying throughout: no crawl window
    EXPECT_TRUE(CutClip(h, 30, "crawl", CuttingRule{}).empty());
}

// ---- the database on the shared clips ------------------------------------------------

class SharedDatabase : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (testing::SharedCmuDir().empty()) return;
        config_ = new DatabaseConfig;
        const auto clips = mocap::LoadCollection(testing::SharedCmuDir(), "cmu", config_->labels);
        examples_ = new std::vector<MotionExample>(
            MakeExamples(PrepareSourceClips(clips, *config_), *config_));
        db_ = new MotionDatabase(MotionDatabase::Build(*examples_, *config_, "CMU (tests)"));
    }
    static void TearDownTestSuite() {
        delete db_;
        delete examples_;
        delete config_;
    }
    static DatabaseConfig* config_;
    static std::vector<MotionExample>* examples_;
    static MotionDatabase* db_;
};
DatabaseConfig* SharedDatabase::config_ = nullptr;
std::vector<MotionExample>* SharedDatabase::examples_ = nullptr;
MotionDatabase* SharedDatabase::db_ = nullptr;

TEST_F(SharedDatabase, HasEveryLabelAndThreeComponentsHoldNinetyPercent) {
    MOCAPNAV_NEED_SHARED_DATA();
    for (const char* l : {"walk", "run", "jump", "bend"}) {
        EXPECT_GT(std::count(db_->example_labels().begin(), db_->example_labels().end(), l), 0)
            << l;
    }
    EXPECT_EQ(db_->pca().components(), 3);
    EXPECT_GE(db_->pca().ExplainedShare(3), 0.9);  // the paper's claim for k = 3
}

TEST_F(SharedDatabase, ExamplesClassifyAsTheirOwnLabelWhenInTheDatabase) {
    MOCAPNAV_NEED_SHARED_DATA();
    const BehaviourClassifier classifier(*db_);
    int correct = 0;
    for (const MotionExample& e : db_->examples()) {
        const Classification c = classifier.Classify(e.height_vector);
        EXPECT_NEAR(c.distance, 0.0, 1e-9);  // it finds itself
        correct += c.label == e.label ? 1 : 0;
    }
    EXPECT_GE(correct, static_cast<int>(db_->examples().size()) - 1);
}

TEST_F(SharedDatabase, LeaveOneClipOutAccuracyIsAboveTheMeasuredFloor) {
    MOCAPNAV_NEED_SHARED_DATA();
    const EvalResult r = Evaluate(*examples_, *config_, EvalMethod::kKernelPca, HoldOut::kClip);
    std::printf("%s", r.ToString().c_str());
    // Measured 84.2% (32 of 38) with the defaults; every miss is one of the 6 examples of the
    // single CMU bend clip, which has nothing left to learn from when it is held out.
    EXPECT_GE(r.accuracy(), 0.80);
    EXPECT_GE(static_cast<double>(r.correct) / (r.total - r.unlearnable), 0.95);
    EXPECT_EQ(static_cast<int>(r.misses.size()), r.total - r.correct);
    for (const std::string& m : r.misses) EXPECT_NE(m.find("cmu/02_06"), std::string::npos) << m;
    const EvalResult raw = Evaluate(*examples_, *config_, EvalMethod::kRawVectors, HoldOut::kClip);
    EXPECT_GE(raw.accuracy(), 0.7);
}

// Plain PCA (the covariance's eigenvectors, by an SVD of the data) finds the kernel route's
// components, so every held-out clip gets the same vote.
TEST_F(SharedDatabase, CovariancePcaVotesAsKernelPcaDoes) {
    MOCAPNAV_NEED_SHARED_DATA();
    const EvalResult k = Evaluate(*examples_, *config_, EvalMethod::kKernelPca, HoldOut::kClip);
    const EvalResult c = Evaluate(*examples_, *config_, EvalMethod::kCovariancePca, HoldOut::kClip);
    EXPECT_EQ(c.correct, k.correct);
    EXPECT_EQ(c.confusion, k.confusion);
    EXPECT_EQ(c.misses, k.misses);
}

// With the ACCAD clips (the default data): crawl is a behaviour of its own, told from bend.
TEST(SharedDatabaseWithAccad, CrawlsAreToldApartLeavingOneClipOut) {
    MOCAPNAV_NEED_SHARED_DATA();
    const std::filesystem::path accad = testing::SharedCmuDir().parent_path() / "accad";
    if (!std::filesystem::exists(accad / "MANIFEST.tsv")) GTEST_SKIP() << "no ACCAD folder";
    const DatabaseConfig config;
    auto clips = mocap::LoadCollection(testing::SharedCmuDir(), "cmu", config.labels);
    for (auto& c : mocap::LoadCollection(accad, "accad", config.labels))
        clips.push_back(std::move(c));
    const auto examples = MakeExamples(PrepareSourceClips(clips, config), config);
    const EvalResult r = Evaluate(examples, config, EvalMethod::kKernelPca, HoldOut::kClip);
    std::printf("%s", r.ToString().c_str());
    const size_t crawl = static_cast<size_t>(std::find(r.labels.begin(), r.labels.end(), "crawl") -
                                             r.labels.begin());
    ASSERT_LT(crawl, r.labels.size());
    EXPECT_GE(r.confusion[crawl][crawl], 4);  // both ACCAD crawls, their rests left out
    EXPECT_DOUBLE_EQ(r.Recall(crawl), 1.0);
    EXPECT_DOUBLE_EQ(r.Precision(crawl), 1.0);
    // At least 95% (issue 35). Walk against run by the pelvis's excursion: the turning runs
    // the principal components took for walks (ACCAD c14 twice, c18) are runs.
    EXPECT_GE(r.accuracy(), 0.95);
    // One vote in all three components (the paper's) took held-out bends for runs: 82.5%,
    // bend recall 2 of 11 (CMU 02_06's six ducks among the misses). The behaviour voted on
    // in the first two components tells them apart: bend recall 10 of 11.
    DatabaseConfig one_vote = config;
    one_vote.behaviour_components = 0;
    const EvalResult single = Evaluate(examples, one_vote, EvalMethod::kKernelPca, HoldOut::kClip);
    EXPECT_GT(r.accuracy(), single.accuracy() + 0.05);
    const size_t bend =
        static_cast<size_t>(std::find(r.labels.begin(), r.labels.end(), "bend") - r.labels.begin());
    ASSERT_LT(bend, r.labels.size());
    EXPECT_GE(r.Recall(bend), 0.8);
    EXPECT_LT(single.Recall(bend), 0.5);
    // Walk and run as one behaviour (the walk/run): measured 96.8% (92 of 95; 87.6%
    // with one vote). Exactly the walk/run confusions count.
    const size_t walk =
        static_cast<size_t>(std::find(r.labels.begin(), r.labels.end(), "walk") - r.labels.begin());
    const size_t run =
        static_cast<size_t>(std::find(r.labels.begin(), r.labels.end(), "run") - r.labels.begin());
    ASSERT_LT(walk, r.labels.size());
    ASSERT_LT(run, r.labels.size());
    EXPECT_NEAR(r.LocomotionAsOneAccuracy() * r.total,
                r.correct + r.confusion[walk][run] + r.confusion[run][walk], 1e-9);
    EXPECT_GE(r.LocomotionAsOneAccuracy(), 0.95);
    EXPECT_GE(r.Recall(run), 0.9);  // the turning runs are runs
}

// With the extra clips too (--with-extra): the SFU crawl walks and turns for 3 s before it gets
// down; only its crawling enters as crawl examples. Its vaults stay jump examples: held out,
// each is taken for a jump, and leaving them out of the database costs the SFU hops.
TEST(SharedDatabaseWithExtra, OnlyCrawlingIsACrawlAndVaultsAreJumps) {
    MOCAPNAV_NEED_SHARED_DATA();
    const std::filesystem::path accad = testing::SharedCmuDir().parent_path() / "accad";
    const std::filesystem::path extra = testing::SharedExtraDir();
    if (!std::filesystem::exists(accad / "MANIFEST.tsv") || extra.empty())
        GTEST_SKIP() << "no ACCAD or extra folder";
    const DatabaseConfig config;
    auto clips = mocap::LoadCollection(testing::SharedCmuDir(), "cmu", config.labels);
    for (const auto& [dir, name] : {std::pair{accad, "accad"}, std::pair{extra, "extra"}}) {
        for (auto& c : mocap::LoadCollection(dir, name, config.labels))
            clips.push_back(std::move(c));
    }
    const auto examples = MakeExamples(PrepareSourceClips(clips, config), config);
    int sfu_crawl = 0, vaults = 0;
    for (const MotionExample& e : examples) {
        if (e.clip == "sfu_Crawling001") {
            ++sfu_crawl;
            // It is down on hands and knees from 3.5 s (walking and turning before).
            EXPECT_GT(e.window.first, 3.5 * e.fps) << "a window before the SFU crawler got down";
        }
        if (e.clip.find("Vault") != std::string::npos) {
            ++vaults;
            EXPECT_EQ(e.label, "jump");
        }
    }
    EXPECT_GE(sfu_crawl, 1);
    EXPECT_GE(vaults, 2);
    const EvalResult r = Evaluate(examples, config, EvalMethod::kKernelPca, HoldOut::kClip);
    std::printf("%s", r.ToString().c_str());
    for (const std::string& miss : r.misses) {
        EXPECT_EQ(miss.find("Vault"), std::string::npos) << miss;
        EXPECT_EQ(miss.find("sfu_Crawling001"), std::string::npos) << miss;
    }
    // Measured 92.5% (124 of 134), 95.5% with walk and run as one; 82.4% when the SFU crawl's
    // walking windows were crawl examples, 88.7% without the vaults.
    EXPECT_GE(r.accuracy(), 0.90);
    EXPECT_GE(r.LocomotionAsOneAccuracy(), 0.93);
}

TEST_F(SharedDatabase, SaveLoadGivesIdenticalClassification) {
    MOCAPNAV_NEED_SHARED_DATA();
    const auto dir = testing::ScratchDir("motiondb_io");
    db_->Save(dir / "db.bin");
    const MotionDatabase loaded = MotionDatabase::Load(dir / "db.bin");
    EXPECT_EQ(loaded.examples().size(), db_->examples().size());
    EXPECT_EQ(loaded.reject_distance(), db_->reject_distance());
    const BehaviourClassifier a(*db_), b(loaded);
    for (const MotionExample& e : db_->examples()) {
        const Eigen::VectorXd q =
            e.height_vector + Eigen::VectorXd::Constant(e.height_vector.size(), 0.05);
        const Classification ca = a.Classify(q), cb = b.Classify(q);
        EXPECT_EQ(ca.label, cb.label);
        EXPECT_EQ(ca.neighbours, cb.neighbours);
        EXPECT_EQ(ca.distance, cb.distance);  // bit-identical
    }
}

TEST_F(SharedDatabase, BadDatabaseFilesAreRejectedClearly) {
    MOCAPNAV_NEED_SHARED_DATA();
    const auto dir = testing::ScratchDir("motiondb_bad");
    db_->Save(dir / "db.bin");
    const std::string good = core::ReadFile(dir / "db.bin");
    auto expect_error = [&](const std::string& bytes, const std::string& phrase) {
        core::WriteFileAtomic(dir / "bad.bin", bytes);
        try {
            MotionDatabase::Load(dir / "bad.bin");
            ADD_FAILURE() << "accepted: " << phrase;
        } catch (const core::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("bad.bin"), std::string::npos) << e.what();
        }
    };
    expect_error(good.substr(0, good.size() / 2), "cut short");
    expect_error(good.substr(0, 14), "byte 12: the file is cut short inside the header length");
    expect_error(good + "xx", "it has " + std::to_string(good.size() + 2));
    std::string other_version = good;
    other_version[8] = 7;
    expect_error(other_version, "byte 8: mocapnav motion database format version 7");
    std::string big_endian = good;
    std::swap(big_endian[8], big_endian[11]);
    std::swap(big_endian[9], big_endian[10]);
    expect_error(big_endian, "big-endian");
    // A length field that would need more bytes than the file holds is refused, not allocated.
    std::string huge = good;
    for (int i = 12; i < 20; ++i) huge[static_cast<size_t>(i)] = '\x7f';
    expect_error(huge, "byte 12: header length");
    std::string flipped = good;
    flipped[good.size() - 100] ^= 0x40;
    expect_error(flipped, "checksum mismatch");
    expect_error("GIF89a not a database at all", "byte 0: not a mocapnav motion database");
}

TEST(DatabaseConfig, UnknownKeyNamesFileLineAndPath) {
    const auto dir = testing::ScratchDir("motiondb_config");
    std::ofstream(dir / "c.yaml") << "components: 3\ncutting:\n  window_s: 2\n  windw_s: 3\n";
    try {
        DatabaseConfig::FromYaml(dir / "c.yaml");
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_EQ(e.where().line, 4) << e.what();
        EXPECT_NE(std::string(e.what()).find("cutting.windw_s: unknown key"), std::string::npos)
            << e.what();
    }
}

TEST(BehaviourClassifier, RejectsAQueryFarFromEveryExample) {
    std::vector<MotionExample> ex(4);
    const char* labels[] = {"walk", "walk", "jump", "jump"};
    for (size_t i = 0; i < ex.size(); ++i) {
        ex[i].label = labels[i];
        ex[i].clip = "c" + std::to_string(i);
        ex[i].height_vector = Eigen::VectorXd::Constant(10, i < 2 ? 1.0 : 2.0) +
                              Eigen::VectorXd::LinSpaced(10, 0, 0.01 * i);
    }
    DatabaseConfig config;
    config.vector.m = 2;
    config.neighbours = 1;
    const MotionDatabase db = MotionDatabase::Build(ex, config, "synthetic");
    const BehaviourClassifier c(db);
    EXPECT_EQ(c.Classify(Eigen::VectorXd::Constant(10, 1.0)).label, "walk");
    EXPECT_EQ(c.Classify(Eigen::VectorXd::Constant(10, 2.02)).label, "jump");
    const Classification far = c.Classify(Eigen::VectorXd::Constant(10, 40.0));
    EXPECT_EQ(far.label, "unknown");
    EXPECT_EQ(far.nearest_label, "jump");
}

}  // namespace
}  // namespace mocapnav::motiondb
