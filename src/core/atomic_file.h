#pragma once
// Files are written whole or not at all: to a temporary name beside the target, then renamed.
// An interrupted run never leaves a half-written file that a rerun would take for done.

#include <filesystem>
#include <string>
#include <string_view>

namespace mocapnav::core {

// Whether `path` names a regular file (after links). Never throws: a name too long for the
// file system, or a folder that cannot be searched, is simply not a file.
bool IsFile(const std::filesystem::path& path);

// Reads a whole file; throws InputError naming the file when it cannot be read.
std::string ReadFile(const std::filesystem::path& path);

// Writes `contents` to `path` atomically (temporary file + rename). Creates parent folders.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view contents);

// A temporary path beside a target, for writers that need a file name (image, video and VTK
// libraries). Commit() renames it onto the target; otherwise the destructor removes it.
class TempFile {
  public:
    explicit TempFile(std::filesystem::path target);
    ~TempFile();
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;

    // The temporary path to write to. It keeps the target's extension, since some writers
    // choose the format by it.
    const std::filesystem::path& path() const { return temp_; }
    const std::filesystem::path& target() const { return target_; }
    // Renames the temporary file onto the target; throws InputError when that fails.
    void Commit();

  private:
    std::filesystem::path target_;
    std::filesystem::path temp_;
    bool committed_ = false;
};

}  // namespace mocapnav::core
