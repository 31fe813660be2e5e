#pragma once
// The report's shared markup pieces (internal to the report module): escaping, relative
// links, label chips, number formats and the page's style and scripts.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace mocapnav::report {

std::string Html(const std::string& s);
// A path relative to `from_dir`, with URL-unsafe characters escaped.
std::string Link(const std::filesystem::path& file, const std::filesystem::path& from_dir);
// j[a][b] when it is a number, else 0.
double Num(const nlohmann::json& j, const char* a, const char* b);
// A scenario's planning time: roadmap, query and smoothing.
double PlanningS(const nlohmann::json& m);
// A label list as "walk-jump-walk", and as coloured chips.
std::string Labels(const nlohmann::json& j, const char* key);
std::string Chips(const nlohmann::json& j, const char* key);
std::string Seconds(double s);

// <head> of a report page: title, style, the missing-file check and sortable tables.
std::string PageHead(const std::string& title);

}  // namespace mocapnav::report
