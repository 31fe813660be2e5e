#pragma once
// Progress of a batch on the terminal: a line per scenario (stage, frame k of n, elapsed,
// estimated remaining), redrawn in place twice a second; a batch of more than kRowsShown
// shows how many have finished and a line per running one instead. Silent when standard error
// is not a terminal (CI logs, cluster jobs), apart from one line per finished scenario.

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/stage.h"

namespace mocapnav::batch {

class BatchProgress {
  public:
    BatchProgress(const std::vector<std::string>& names, bool interactive);
    ~BatchProgress();
    BatchProgress(const BatchProgress&) = delete;
    BatchProgress& operator=(const BatchProgress&) = delete;

    void Started(int scenario);
    void Stage(int scenario, core::Stage stage);
    void Frame(int scenario, int done, int total);
    void Finished(int scenario, const std::string& status, double seconds);

    static constexpr size_t kRowsShown = 20;
    // What the terminal shows now, a line each.
    std::vector<std::string> Lines(double now);

  private:
    struct Row {
        std::string name, state = "waiting";
        double start = 0, frames_start = 0;
        int done = 0, total = 0;
        bool running = false, finished = false;
    };
    std::string Line(const Row& r, double now) const;
    std::vector<std::string> Drawing(double now) const;  // holds mutex_
    void Draw();                                         // holds mutex_
    void Loop();

    bool interactive_;
    std::vector<Row> rows_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool stop_ = false;
    int drawn_ = 0;
    std::thread thread_;
};

}  // namespace mocapnav::batch
