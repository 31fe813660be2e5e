#include "mocap/manifest.h"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include <fast_float/fast_float.h>
#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/checked_number.h"
#include "core/error.h"

namespace mocapnav::mocap {
namespace {

std::vector<std::string> SplitTabs(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, '\t')) out.push_back(cell);
    if (!line.empty() && line.back() == '\t') out.emplace_back();
    return out;
}

class Row {
  public:
    Row(const std::map<std::string, size_t>& columns, std::vector<std::string> cells,
        std::string file, int line)
        : columns_(columns), cells_(std::move(cells)), file_(std::move(file)), line_(line) {}

    std::string Text(const std::string& column, bool required = true) const {
        const auto it = columns_.find(column);
        if (it == columns_.end() || it->second >= cells_.size()) {
            if (required)
                throw core::InputError({file_, line_}, fmt::format("missing column '{}'", column));
            return {};
        }
        return cells_[it->second];
    }
    std::string FirstOf(const std::string& a, const std::string& b) const {
        return columns_.count(a) ? Text(a) : Text(b, false);
    }
    double Number(const std::string& column, bool required) const {
        const std::string t = Text(column, required);
        if (t.empty()) {
            if (required)
                throw core::InputError({file_, line_}, fmt::format("column '{}' is empty", column));
            return std::numeric_limits<double>::quiet_NaN();
        }
        double v = 0;
        const auto r = fast_float::from_chars(t.data(), t.data() + t.size(), v);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v)) {
            throw core::InputError({file_, line_},
                                   fmt::format("column '{}': '{}' is not a number", column, t));
        }
        return v;
    }
    std::vector<int> IntList(const std::string& column) const {
        std::vector<int> out;
        std::string t = Text(column, false);
        std::istringstream in(t);
        std::string item;
        while (std::getline(in, item, ',')) {
            if (item.empty()) continue;
            out.push_back(core::ParseInteger<int>(
                item, {0}, {file_, line_}, fmt::format("column '{}', a frame index", column)));
        }
        return out;
    }

  private:
    const std::map<std::string, size_t>& columns_;
    std::vector<std::string> cells_;
    std::string file_;
    int line_;
};

}  // namespace

const ManifestEntry* Manifest::Find(const std::string& file) const {
    for (const ManifestEntry& e : entries) {
        if (e.file == file) return &e;
    }
    return nullptr;
}

Manifest ReadManifest(const std::filesystem::path& path) {
    Manifest manifest;
    manifest.path = path;
    std::istringstream in(core::ReadFile(path));
    std::string line;
    std::map<std::string, size_t> columns;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        std::vector<std::string> cells = SplitTabs(line);
        if (columns.empty()) {
            for (size_t i = 0; i < cells.size(); ++i) columns[cells[i]] = i;
            for (const char* need : {"file", "label", "unit_to_m"}) {
                if (!columns.count(need))
                    throw core::InputError({path.string(), 1}, fmt::format("no '{}' column", need));
            }
            continue;
        }
        const Row row(columns, std::move(cells), path.string(), line_no);
        ManifestEntry e;
        e.line = line_no;
        e.file = row.Text("file");
        e.id = row.FirstOf("cmu_id", "source_id");
        e.description = row.FirstOf("cmu_description", "source_description");
        e.label = row.Text("label");
        e.skeleton = row.Text("skeleton", false);
        e.license = row.Text("license", false);
        e.notes = row.Text("notes", false);
        e.unit_to_m = row.Number("unit_to_m", true);
        if (!(e.unit_to_m > 0))
            throw core::InputError({path.string(), line_no}, "unit_to_m must be positive");
        e.header_frame_time_s = row.Number("frame_time", false);
        e.effective_fps = row.Number("effective_fps", false);
        e.skip_frames = row.IntList("leading_frames_to_skip");
        e.ref_hips_height_m = row.Number("hips_height_median_m", false);
        e.ref_head_min_m = row.Number("head_min_m", false);
        e.ref_ground_speed_mps = row.Number("mean_ground_speed_mps", false);
        e.ref_net_turn_deg = row.Number("net_turn_deg_left_positive", false);
        manifest.entries.push_back(std::move(e));
    }
    if (columns.empty()) throw core::InputError({path.string()}, "empty manifest");
    return manifest;
}

}  // namespace mocapnav::mocap
