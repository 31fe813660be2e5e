// compare.json and junit.xml of a comparison.

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "compare/comparison.h"
#include "core/markup.h"

namespace mocapnav::compare {
namespace {

std::string Xml(const std::string& s) { return core::EscapeMarkup(s); }

}  // namespace

nlohmann::json Comparison::ToJson() const {
    nlohmann::json j = {{"format", "mocapnav-compare/1"},
                        {"status", status},
                        {"seconds", seconds},
                        {"machine", machine},
                        {"baseline", baseline},
                        {"candidate", candidate},
                        {"scenarios", nlohmann::json::array()}};
    for (const ScenarioComparison& s : scenarios) {
        nlohmann::json js = {{"name", s.name},
                             {"status", s.status},
                             {"isa", s.isa},
                             {"checks", nlohmann::json::array()},
                             {"frames", nlohmann::json::array()}};
        for (const Check& c : s.checks)
            js["checks"].push_back(
                {{"name", c.name}, {"status", c.status}, {"message", c.message}});
        for (const FrameResult& f : s.frames) {
            const FrameMetrics& m = f.metrics;
            nlohmann::json jf = {{"index", f.index},
                                 {"file", f.file},
                                 {"status", f.status},
                                 {"psnr_db", m.psnr_db},
                                 {"ssim", m.ssim},
                                 {"mae", m.mae},
                                 {"rmse", m.rmse},
                                 {"max_abs", m.max_abs},
                                 {"max_at", {m.max_x, m.max_y, m.max_channel}},
                                 {"fail_fraction", m.fail_fraction},
                                 {"flip", m.flip}};
            if (f.noise)
                jf["noise"] = {{"significant_fraction", f.noise->significant_fraction},
                               {"significant_channels", f.noise->significant},
                               {"tested_channels", f.noise->tested},
                               {"max_t", f.noise->max_t},
                               {"max_t_at", {f.noise->max_x, f.noise->max_y}},
                               {"critical_t", f.noise->critical_t},
                               {"dof", f.noise->dof}};
            if (!f.difference_map.empty()) jf["difference_map"] = f.difference_map;
            js["frames"].push_back(jf);
        }
        j["scenarios"].push_back(js);
    }
    return j;
}

std::string Comparison::ToJunit() const {
    int tests = 0, failures = 0;
    std::string cases;
    for (const ScenarioComparison& s : scenarios) {
        for (const Check& c : s.checks) {
            ++tests;
            cases += fmt::format("    <testcase classname=\"{}\" name=\"{}\">", Xml(s.name),
                                 Xml(c.name));
            if (c.status == "fail") {
                ++failures;
                cases += fmt::format("<failure message=\"{}\"/>", Xml(c.message));
            } else if (c.status == "warn") {
                cases += fmt::format("<system-out>warning: {}</system-out>", Xml(c.message));
            }
            cases += "</testcase>\n";
        }
    }
    return fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"mocapnav compare\" "
        "tests=\"{0}\" failures=\"{1}\" time=\"{2:.3f}\">\n  <testsuite name=\"mocapnav compare\" "
        "tests=\"{0}\" failures=\"{1}\" time=\"{2:.3f}\">\n{3}  </testsuite>\n</testsuites>\n",
        tests, failures, seconds, cases);
}

}  // namespace mocapnav::compare
