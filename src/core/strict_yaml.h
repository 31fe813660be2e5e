#pragma once
// Strict reading of YAML inputs (pbrt-style): every value knows its file, line, column and
// dotted key path ("obstacles[2].box.size"), and keys nobody reads are errors.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/checked_number.h"
#include "core/error.h"

namespace mocapnav::core {

class YamlValue {
  public:
    // Parses a file; syntax errors become InputError with the file's line and column.
    static YamlValue LoadFile(const std::filesystem::path& path);
    // Parses text (for tests and embedded defaults); `name` stands in for the file name.
    static YamlValue LoadString(const std::string& text, const std::string& name);

    const std::string& path() const { return path_; }
    SourceLocation where() const;
    // Throws InputError "file:line:col: path: message".
    [[noreturn]] void Fail(const std::string& message) const;

    bool IsMap() const { return node_.IsMap(); }
    bool IsList() const { return node_.IsSequence(); }
    bool IsNull() const { return !node_ || node_.IsNull(); }

    // ---- maps ---------------------------------------------------------------------------
    // Fails unless this is a map whose keys are all in `known` (naming the first unknown one).
    void ExpectKeys(const std::vector<std::string>& known) const;
    bool Has(const std::string& key) const;
    // The value of a key; fails when it is missing.
    YamlValue operator[](const std::string& key) const;
    std::optional<YamlValue> Find(const std::string& key) const;
    // The keys of a map, in file order.
    std::vector<std::string> Keys() const;

    // ---- lists --------------------------------------------------------------------------
    std::vector<YamlValue> Items() const;

    // ---- scalars ------------------------------------------------------------------------
    double AsDouble() const;
    // A whole number in `range` ("64" or "64.0"); anything else fails naming the range.
    int AsInt(IntRange<int> range = {}) const;
    std::int64_t AsInt64(IntRange<std::int64_t> range = {}) const;
    bool AsBool() const;
    std::string AsString() const;
    // A list of exactly `n` numbers (any length when n == 0).
    std::vector<double> AsDoubles(size_t n = 0) const;
    // A list of exactly `n` whole numbers, each in `range`.
    std::vector<int> AsInts(size_t n, IntRange<int> range = {}) const;
    std::vector<std::string> AsStrings() const;

    // Reads an optional key into `out` (unchanged when absent).
    void Read(const std::string& key, double& out) const;
    void Read(const std::string& key, int& out, IntRange<int> range = {}) const;
    void Read(const std::string& key, bool& out) const;
    void Read(const std::string& key, std::string& out) const;
    void Read(const std::string& key, std::vector<std::string>& out) const;

  private:
    YamlValue(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);
    // The text of a map key; fails (naming its line) when the key is a list or a map.
    std::string KeyName(const YAML::Node& key) const;
    YAML::Node node_;
    std::shared_ptr<const std::string> file_;
    std::string path_;
};

}  // namespace mocapnav::core
