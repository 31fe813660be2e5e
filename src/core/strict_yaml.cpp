#include "core/strict_yaml.h"
#include "core/atomic_file.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace mocapnav::core {

YamlValue::YamlValue(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

YamlValue YamlValue::LoadFile(const std::filesystem::path& path) {
    if (!IsFile(path)) throw InputError({path.string()}, "file not found (or not a file)");
    try {
        return YamlValue(YAML::LoadFile(path.string()),
                         std::make_shared<std::string>(path.string()), "");
    } catch (const YAML::Exception& e) {
        throw InputError({path.string(), e.mark.line + 1, e.mark.column + 1},
                         "YAML syntax error: " + e.msg);
    }
}

YamlValue YamlValue::LoadString(const std::string& text, const std::string& name) {
    try {
        return YamlValue(YAML::Load(text), std::make_shared<std::string>(name), "");
    } catch (const YAML::Exception& e) {
        throw InputError({name, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
    }
}

SourceLocation YamlValue::where() const {
    const YAML::Mark m = node_ ? node_.Mark() : YAML::Mark::null_mark();
    return {*file_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
}

void YamlValue::Fail(const std::string& message) const {
    throw InputError(where(), path_.empty() ? message : fmt::format("{}: {}", path_, message));
}

std::string YamlValue::KeyName(const YAML::Node& key) const {
    // A list or a map as a key ("{center:, [0, 0, 1]}" reads so) names nothing.
    if (!key.IsScalar())
        YamlValue(key, file_, path_).Fail("expected a key name, found a list or a map");
    return key.Scalar();
}

void YamlValue::ExpectKeys(const std::vector<std::string>& known) const {
    if (!node_.IsMap()) Fail("expected a map of keys");
    for (const auto& kv : node_) {
        const std::string key = KeyName(kv.first);
        if (std::find(known.begin(), known.end(), key) == known.end()) {
            const YamlValue k(kv.first, file_, path_.empty() ? key : path_ + "." + key);
            k.Fail(fmt::format("unknown key (expected one of: {})", fmt::join(known, ", ")));
        }
    }
}

bool YamlValue::Has(const std::string& key) const { return node_.IsMap() && node_[key]; }

YamlValue YamlValue::operator[](const std::string& key) const {
    if (!node_.IsMap()) Fail("expected a map of keys");
    const YAML::Node child = node_[key];
    if (!child) Fail(fmt::format("missing key '{}'", key));
    return YamlValue(child, file_, path_.empty() ? key : path_ + "." + key);
}

std::optional<YamlValue> YamlValue::Find(const std::string& key) const {
    if (!Has(key)) return std::nullopt;
    return (*this)[key];
}

std::vector<std::string> YamlValue::Keys() const {
    std::vector<std::string> keys;
    if (!node_.IsMap()) Fail("expected a map of keys");
    for (const auto& kv : node_) keys.push_back(KeyName(kv.first));
    return keys;
}

std::vector<YamlValue> YamlValue::Items() const {
    if (!node_.IsSequence()) Fail("expected a list");
    std::vector<YamlValue> out;
    for (size_t i = 0; i < node_.size(); ++i)
        out.push_back(YamlValue(node_[i], file_, fmt::format("{}[{}]", path_, i)));
    return out;
}

double YamlValue::AsDouble() const {
    if (!node_.IsScalar()) Fail("expected a number");
    double v = 0;
    try {
        v = node_.as<double>();
    } catch (const YAML::Exception&) {
        Fail(fmt::format("expected a number, found '{}'", node_.Scalar()));
    }
    if (!std::isfinite(v)) Fail("number is not finite");
    return v;
}

int YamlValue::AsInt(IntRange<int> range) const {
    if (!node_.IsScalar()) Fail("expected a whole number");
    return ParseInteger<int>(node_.Scalar(), range, where(), path_);
}

std::int64_t YamlValue::AsInt64(IntRange<std::int64_t> range) const {
    if (!node_.IsScalar()) Fail("expected a whole number");
    return ParseInteger<std::int64_t>(node_.Scalar(), range, where(), path_);
}

bool YamlValue::AsBool() const {
    if (!node_.IsScalar()) Fail("expected true or false");
    try {
        return node_.as<bool>();
    } catch (const YAML::Exception&) {
        Fail(fmt::format("expected true or false, found '{}'", node_.Scalar()));
    }
}

std::string YamlValue::AsString() const {
    if (!node_.IsScalar()) Fail("expected a text value");
    return node_.Scalar();
}

std::vector<double> YamlValue::AsDoubles(size_t n) const {
    if (!node_.IsSequence())
        Fail(n ? fmt::format("expected a list of {} numbers", n) : "expected a list of numbers");
    if (n && node_.size() != n) Fail(fmt::format("expected {} numbers, found {}", n, node_.size()));
    std::vector<double> out;
    for (const YamlValue& item : Items()) out.push_back(item.AsDouble());
    return out;
}

std::vector<int> YamlValue::AsInts(size_t n, IntRange<int> range) const {
    if (!node_.IsSequence()) Fail(fmt::format("expected a list of {} whole numbers", n));
    if (node_.size() != n)
        Fail(fmt::format("expected {} whole numbers, found {}", n, node_.size()));
    std::vector<int> out;
    for (const YamlValue& item : Items()) out.push_back(item.AsInt(range));
    return out;
}

std::vector<std::string> YamlValue::AsStrings() const {
    std::vector<std::string> out;
    for (const YamlValue& item : Items()) out.push_back(item.AsString());
    return out;
}

void YamlValue::Read(const std::string& key, double& out) const {
    if (auto v = Find(key)) out = v->AsDouble();
}
void YamlValue::Read(const std::string& key, int& out, IntRange<int> range) const {
    if (auto v = Find(key)) out = v->AsInt(range);
}
void YamlValue::Read(const std::string& key, bool& out) const {
    if (auto v = Find(key)) out = v->AsBool();
}
void YamlValue::Read(const std::string& key, std::string& out) const {
    if (auto v = Find(key)) out = v->AsString();
}
void YamlValue::Read(const std::string& key, std::vector<std::string>& out) const {
    if (auto v = Find(key)) out = v->AsStrings();
}

}  // namespace mocapnav::core
