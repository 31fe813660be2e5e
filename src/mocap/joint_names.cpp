#include "mocap/joint_names.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace mocapnav::mocap {
namespace {

// Words that only say which rig or exporter wrote the file.
constexpr std::array<std::string_view, 12> kRigWords = {
    "mixamorig", "cc",         "base", "rl",  "bip", "bip01",
    "character", "character1", "def",  "mch", "org", "jnt"};

// Synonyms of each canonical part word (after NameWords). Order matters: the first match wins.
const std::vector<std::pair<std::string, std::vector<std::string>>>& Synonyms() {
    static const std::vector<std::pair<std::string, std::vector<std::string>>> k = {
        {"toe", {"toe", "toes", "toebase", "ball", "toe0"}},
        {"foot", {"foot", "ankle", "tarsal"}},
        {"shin", {"shin", "calf", "knee", "leg", "lowerleg", "tibia", "crus"}},
        {"thigh", {"thigh", "upleg", "upperleg", "femur", "hip", "upper"}},
        {"head", {"head", "skull"}},
        {"neck", {"neck"}},
        {"hand", {"hand", "wrist"}},
        {"arm", {"arm", "forearm", "shoulder", "clavicle", "collar", "humerus", "elbow"}},
        {"pelvis", {"pelvis", "hips", "root"}},
        {"spine", {"spine", "chest", "torso", "abdomen", "back", "thorax", "lowerback"}},
    };
    return k;
}

bool Has(const std::vector<std::string>& words, std::string_view w) {
    return std::find(words.begin(), words.end(), w) != words.end();
}

}  // namespace

std::vector<std::string> NameWords(std::string_view name) {
    if (const size_t colon = name.rfind(':'); colon != std::string_view::npos)
        name = name.substr(colon + 1);
    std::vector<std::string> words;
    std::string cur;
    const auto flush = [&] {
        if (!cur.empty()) words.push_back(cur);
        cur.clear();
    };
    for (size_t i = 0; i < name.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(name[i]);
        if (!std::isalnum(c)) {
            flush();
            continue;
        }
        // A new word at a lower-to-upper change ("LeftUpLeg") and at letter/digit changes.
        if (!cur.empty()) {
            const unsigned char p = static_cast<unsigned char>(name[i - 1]);
            const bool upper_after_lower = std::isupper(c) && std::islower(p);
            const bool acronym_end = std::isupper(c) && std::isupper(p) && i + 1 < name.size() &&
                                     std::islower(static_cast<unsigned char>(name[i + 1]));
            if (upper_after_lower || acronym_end ||
                (std::isdigit(c) != 0) != (std::isdigit(p) != 0))
                flush();
        }
        cur += static_cast<char>(std::tolower(c));
    }
    flush();
    // "up leg" and "upper leg" read as one word; rig prefixes and bare numbers go.
    std::vector<std::string> out;
    for (size_t i = 0; i < words.size(); ++i) {
        const std::string& w = words[i];
        if ((w == "up" || w == "upper" || w == "lower" || w == "fore" || w == "low") &&
            i + 1 < words.size() &&
            (words[i + 1] == "leg" || words[i + 1] == "arm" || words[i + 1] == "back")) {
            out.push_back(w == "low" ? "lower" + words[i + 1] : w + words[i + 1]);
            ++i;
            continue;
        }
        if (std::find(kRigWords.begin(), kRigWords.end(), w) != kRigWords.end()) continue;
        if (std::all_of(w.begin(), w.end(), [](unsigned char c) { return std::isdigit(c); }))
            continue;
        out.push_back(w);
    }
    return out;
}

Side NameSide(std::string_view name) {
    const std::vector<std::string> words = NameWords(name);
    for (const std::string& w : words) {
        if (w == "left" || w == "l" || w == "lf" || w == "lft") return Side::kLeft;
        if (w == "right" || w == "r" || w == "rt" || w == "rgt") return Side::kRight;
    }
    // "lfemur", "rthigh", "lShin" written as one word: a side letter glued to a part word.
    for (const std::string& w : words) {
        if (w.size() < 3 || (w[0] != 'l' && w[0] != 'r')) continue;
        const std::string rest = w.substr(1);
        for (const auto& [part, synonyms] : Synonyms())
            if (std::find(synonyms.begin(), synonyms.end(), rest) != synonyms.end())
                return w[0] == 'l' ? Side::kLeft : Side::kRight;
    }
    return Side::kNone;
}

std::string NamePart(std::string_view name) {
    std::vector<std::string> words = NameWords(name);
    // "lfemur", "rtibia": a side letter glued to the part word.
    const size_t n = words.size();
    for (size_t i = 0; i < n; ++i)
        if (words[i].size() >= 4 && (words[i][0] == 'l' || words[i][0] == 'r'))
            words.push_back(words[i].substr(1));
    for (const auto& [part, synonyms] : Synonyms())
        for (const std::string& s : synonyms)
            if (Has(words, s)) return part;
    return "";
}

}  // namespace mocapnav::mocap
