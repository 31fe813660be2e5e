#pragma once
// Reading a video back frame by frame (libavformat, libavcodec, libswscale), as 8-bit RGB:
// what `mocapnav compare` needs to compare an MP4 with another, frame by frame.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace mocapnav::render {

class VideoDecoder {
  public:
    // Opens the file's best video stream; InputError naming the file when it cannot.
    explicit VideoDecoder(const std::filesystem::path& path);
    ~VideoDecoder();
    VideoDecoder(const VideoDecoder&) = delete;
    VideoDecoder& operator=(const VideoDecoder&) = delete;

    int width() const;
    int height() const;
    // The next frame in display order as RGB, 3 bytes a pixel, rows from the top; false at
    // the end. A corrupt stream is an InputError naming the file and the frame.
    bool Next(std::vector<std::uint8_t>& rgb);

  private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace mocapnav::render
