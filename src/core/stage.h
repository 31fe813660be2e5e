#pragma once
// One shared set of stage names (Recast-style): every timer, log line and report column uses
// them, so the paper comparison is a join on these names.

#include <array>
#include <chrono>
#include <string>
#include <string_view>

namespace mocapnav::core {

enum class Stage : int {
    kParse,  // reading BVH files
    kForwardKinematics,
    kHeightVectors,   // reduced analysis model (paper Sec. 4.1, 5)
    kPca,             // kernel PCA database (Sec. 5.1)
    kRoadmap,         // PRM learning phase (Sec. 6.1)
    kQuery,           // PRM query: connect, search
    kSmoothing,       // shortcut + Bezier smoothing, path heights
    kSegmentation,    // Sec. 6.2
    kClassification,  // Sec. 6.2
    kSynthesis,       // Sec. 6.3
    kAudit,           // the motion's quality measured: penetration, skating, comparisons
    kBvhBuild,        // Embree scene build
    kRender,
    kEncode,
    kReport,
    kCount
};

inline constexpr int kStageCount = static_cast<int>(Stage::kCount);

// The stable, lower-case name of a stage ("parse", "fk", "roadmap", ...).
std::string_view StageName(Stage stage);

// Accumulated wall time and call count per stage. Not thread-safe: one per scenario.
class StageTimes {
  public:
    void Add(Stage stage, double seconds);
    double Seconds(Stage stage) const { return seconds_[Index(stage)]; }
    int Calls(Stage stage) const { return calls_[Index(stage)]; }
    // Adds another record's times into this one.
    void Merge(const StageTimes& other);
    std::string ToString() const;

  private:
    static int Index(Stage s) { return static_cast<int>(s); }
    std::array<double, kStageCount> seconds_{};
    std::array<int, kStageCount> calls_{};
};

// Monotonic seconds since an arbitrary origin.
double NowSeconds();

// Measures the time from construction to Stop() or destruction.
class Stopwatch {
  public:
    Stopwatch() : start_(NowSeconds()) {}
    double Elapsed() const { return NowSeconds() - start_; }
    void Restart() { start_ = NowSeconds(); }

  private:
    double start_;
};

// Adds the lifetime of the scope to a stage of a StageTimes (which may be null: no timing).
class ScopedStageTimer {
  public:
    ScopedStageTimer(StageTimes* times, Stage stage) : times_(times), stage_(stage) {}
    ~ScopedStageTimer() {
        if (times_) times_->Add(stage_, watch_.Elapsed());
    }
    ScopedStageTimer(const ScopedStageTimer&) = delete;
    ScopedStageTimer& operator=(const ScopedStageTimer&) = delete;

  private:
    StageTimes* times_;
    Stage stage_;
    Stopwatch watch_;
};

}  // namespace mocapnav::core
