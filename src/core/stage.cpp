#include "core/stage.h"

#include <fmt/format.h>

namespace mocapnav::core {

std::string_view StageName(Stage stage) {
    static constexpr std::array<std::string_view, kStageCount> kNames = {
        "parse",     "fk",           "height_vectors", "pca",       "roadmap", "query",
        "smoothing", "segmentation", "classification", "synthesis", "audit",   "bvh_build",
        "render",    "encode",       "report"};
    const int i = static_cast<int>(stage);
    return (i >= 0 && i < kStageCount) ? kNames[i] : std::string_view("unknown");
}

void StageTimes::Add(Stage stage, double seconds) {
    seconds_[Index(stage)] += seconds;
    calls_[Index(stage)] += 1;
}

void StageTimes::Merge(const StageTimes& other) {
    for (int i = 0; i < kStageCount; ++i) {
        seconds_[i] += other.seconds_[i];
        calls_[i] += other.calls_[i];
    }
}

std::string StageTimes::ToString() const {
    std::string s;
    for (int i = 0; i < kStageCount; ++i) {
        if (calls_[i] == 0) continue;
        s += fmt::format("{}{}={:.6f}s", s.empty() ? "" : " ", StageName(static_cast<Stage>(i)),
                         seconds_[i]);
    }
    return s.empty() ? "(no stages timed)" : s;
}

double NowSeconds() {
    using Clock = std::chrono::steady_clock;
    return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

}  // namespace mocapnav::core
