#pragma once
// A read-only view of a whole file through mmap (pages pre-faulted with MAP_POPULATE), the
// cheapest way to see a page-cached file: no copy, no fresh pages to fault in.

#include <filesystem>
#include <string>
#include <string_view>

namespace mocapnav::core {

class MappedFile {
  public:
    // Maps the file; throws InputError naming it when it cannot be opened. Files that cannot
    // be mapped (pipes, empty files) are read into memory instead.
    explicit MappedFile(const std::filesystem::path& path);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    std::string_view text() const { return {data_, size_}; }

  private:
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    bool mapped_ = false;
    std::string fallback_;
};

}  // namespace mocapnav::core
