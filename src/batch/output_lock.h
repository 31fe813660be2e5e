#pragma once
// One batch at a time in an output folder: an advisory lock (flock) on OUTPUT/.mocapnav-batch.lock,
// held while the batch runs and let go by the kernel however the batch ends (even by
// SIGKILL). A second batch asking for a folder another holds is refused at once, told the
// holder's pid and host. Slurm shards write folders of their own and never meet.

#include <filesystem>
#include <string>

namespace mocapnav::batch {

inline constexpr const char* kOutputLockFile = ".mocapnav-batch.lock";

class OutputLock {
  public:
    // Takes the lock or throws core::InputError naming the holder ("pid 123 on host x").
    explicit OutputLock(const std::filesystem::path& output);
    ~OutputLock();
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

  private:
    int fd_ = -1;
};

}  // namespace mocapnav::batch
