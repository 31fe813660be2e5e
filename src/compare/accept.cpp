#include "compare/accept.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "compare/frame_pairs.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace mocapnav::compare {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScenarioFiles[] = {"metrics.json", "plan.json",   "path.csv", "motion.json",
                                          "motion.bvh",   "render.json", "video.mp4"};

// The frame files (by extension) directly in a folder.
std::set<std::string> FrameFilesIn(const fs::path& dir) {
    std::set<std::string> out;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && IsImage(e.path())) out.insert(e.path().filename().string());
    return out;
}

class Planner {
  public:
    Planner(fs::path baseline, fs::path candidate)
        : base_(std::move(baseline)), cand_(std::move(candidate)), fresh_(!fs::exists(base_)) {}

    void Frames(const fs::path& rel) {
        Mirror(rel);
        // Standard-error images only where the baseline keeps them.
        if (fresh_ || fs::is_directory(base_ / rel / "variance")) Mirror(rel / "variance");
    }

    void Scenario(const fs::path& rel) {
        for (const char* f : kScenarioFiles) {
            const fs::path r = rel / f;
            if (!core::IsFile(cand_ / r)) continue;
            if (fresh_ || !fs::exists(base_ / rel) || core::IsFile(base_ / r)) File(r);
        }
        if (fs::is_directory(cand_ / rel / "frames")) Frames(rel / "frames");
    }

    void File(const fs::path& rel) {
        const fs::path a = base_ / rel, b = cand_ / rel;
        if (!core::IsFile(a))
            changes.push_back({AcceptChange::kAdd, rel});
        else if (core::ReadFile(a) != core::ReadFile(b))
            changes.push_back({AcceptChange::kUpdate, rel});
    }

    std::vector<AcceptChange> changes;

  private:
    // The baseline folder's frame files become the candidate's.
    void Mirror(const fs::path& rel) {
        const auto have = FrameFilesIn(base_ / rel), want = FrameFilesIn(cand_ / rel);
        for (const std::string& f : want) File(rel / f);
        for (const std::string& f : have)
            if (!want.count(f)) changes.push_back({AcceptChange::kRemove, rel / f});
    }

    fs::path base_, cand_;
    bool fresh_;
};

}  // namespace

const char* AcceptKindName(AcceptChange::Kind kind) {
    switch (kind) {
        case AcceptChange::kAdd:
            return "add";
        case AcceptChange::kUpdate:
            return "update";
        case AcceptChange::kRemove:
            return "remove";
    }
    return "?";
}

std::vector<AcceptChange> PlanAccept(const fs::path& baseline, const fs::path& candidate) {
    if (!fs::exists(candidate))
        throw core::InputError({candidate.string()}, "candidate: no such file or folder");
    Planner p(baseline, candidate);
    if (!fs::is_directory(candidate)) {
        if (!IsImage(candidate)) throw core::InputError({candidate.string()}, "not an image");
        // A single image: the baseline file is the target itself.
        if (!core::IsFile(baseline) || core::ReadFile(baseline) != core::ReadFile(candidate))
            return {{core::IsFile(baseline) ? AcceptChange::kUpdate : AcceptChange::kAdd, ""}};
        return {};
    }
    if (IsScenario(candidate)) {
        p.Scenario("");
    } else {
        bool any = false;
        for (const auto& e : fs::directory_iterator(candidate)) {
            if (!e.is_directory() || !IsScenario(e.path())) continue;
            p.Scenario(e.path().filename());
            any = true;
        }
        if (!any) {
            if (FrameFilesIn(candidate).empty())
                throw core::InputError({candidate.string()},
                                       "holds no frames, scenario or batch output to accept");
            p.Frames("");
        }
    }
    std::sort(p.changes.begin(), p.changes.end(),
              [](const AcceptChange& a, const AcceptChange& b) { return a.relative < b.relative; });
    return p.changes;
}

void ApplyAccept(const std::vector<AcceptChange>& changes, const fs::path& baseline,
                 const fs::path& candidate) {
    for (const AcceptChange& c : changes) {
        const fs::path target = c.relative.empty() ? baseline : baseline / c.relative;
        if (c.kind == AcceptChange::kRemove) {
            fs::remove(target);
            continue;
        }
        const fs::path source = c.relative.empty() ? candidate : candidate / c.relative;
        fs::create_directories(target.parent_path().empty() ? "." : target.parent_path());
        core::TempFile temp(target);
        fs::copy_file(source, temp.path(), fs::copy_options::overwrite_existing);
        temp.Commit();
    }
}

}  // namespace mocapnav::compare
