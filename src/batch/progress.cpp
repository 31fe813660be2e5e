#include "batch/progress.h"

#include <algorithm>
#include <cstdio>

#include <fmt/format.h>

namespace mocapnav::batch {

BatchProgress::BatchProgress(const std::vector<std::string>& names, bool interactive)
    : interactive_(interactive) {
    for (const auto& n : names) rows_.push_back({n});
    if (interactive_) thread_ = std::thread([this] { Loop(); });
}

BatchProgress::~BatchProgress() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        wake_.notify_all();
    }
    if (thread_.joinable()) thread_.join();
    if (interactive_) {
        std::lock_guard<std::mutex> lock(mutex_);
        Draw();
    }
}

void BatchProgress::Started(int i) {
    std::lock_guard<std::mutex> lock(mutex_);
    Row& r = rows_[static_cast<size_t>(i)];
    r.running = true;
    r.start = core::NowSeconds();
    r.state = "starting";
}

void BatchProgress::Stage(int i, core::Stage stage) {
    std::lock_guard<std::mutex> lock(mutex_);
    Row& r = rows_[static_cast<size_t>(i)];
    r.state = std::string(core::StageName(stage));
    if (stage == core::Stage::kRender) r.frames_start = core::NowSeconds();
}

void BatchProgress::Frame(int i, int done, int total) {
    std::lock_guard<std::mutex> lock(mutex_);
    Row& r = rows_[static_cast<size_t>(i)];
    r.done = done;
    r.total = total;
}

void BatchProgress::Finished(int i, const std::string& status, double seconds) {
    std::lock_guard<std::mutex> lock(mutex_);
    Row& r = rows_[static_cast<size_t>(i)];
    r.running = false;
    r.finished = true;
    r.state = status;
    if (!interactive_) {
        std::fprintf(stderr, "batch: %s: %s (%.1f s)\n", r.name.c_str(), status.c_str(), seconds);
    }
}

std::string BatchProgress::Line(const Row& r, double now) const {
    if (!r.running) return fmt::format("  {:<18} {}", r.name, r.state);
    std::string s = fmt::format("  {:<18} {:<14} {:6.1f} s", r.name, r.state, now - r.start);
    if (r.state == "render" && r.total > 0) {
        s += fmt::format("  frame {} of {}", r.done, r.total);
        if (r.done > 0) {
            const double per = (now - r.frames_start) / r.done;
            s += fmt::format(", about {:.0f} s left", per * (r.total - r.done));
        }
    }
    return s;
}

std::vector<std::string> BatchProgress::Drawing(double now) const {
    std::vector<std::string> out;
    if (rows_.size() <= kRowsShown) {
        for (const Row& r : rows_) out.push_back(Line(r, now));
        return out;
    }
    const auto finished =
        std::count_if(rows_.begin(), rows_.end(), [](const Row& r) { return r.finished; });
    out.push_back(fmt::format("  {} of {} scenarios finished", finished, rows_.size()));
    for (const Row& r : rows_)
        if (r.running) out.push_back(Line(r, now));
    return out;
}

std::vector<std::string> BatchProgress::Lines(double now) {
    std::lock_guard<std::mutex> lock(mutex_);
    return Drawing(now);
}

void BatchProgress::Draw() {
    // Move up over the previous drawing, rewrite it line by line, and clear what a longer
    // one left below.
    if (drawn_ > 0) std::fprintf(stderr, "\x1b[%dA", drawn_);
    const std::vector<std::string> lines = Drawing(core::NowSeconds());
    for (const std::string& line : lines) std::fprintf(stderr, "\r%s\x1b[K\n", line.c_str());
    std::fprintf(stderr, "\x1b[J");
    drawn_ = static_cast<int>(lines.size());
    std::fflush(stderr);
}

void BatchProgress::Loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_) {
        Draw();
        wake_.wait_for(lock, std::chrono::milliseconds(500));
    }
}

}  // namespace mocapnav::batch
