#pragma once
// Video through FFmpeg's libraries (libavformat, libavcodec, libswscale): H.264 in MP4
// (yuv420p so every common player opens it, "faststart" so a browser plays it before it has
// loaded), VP9 in WebM (what any browser plays without H.264), or an animated WebP (a small
// looping preview for pages).
// Written to a temporary file and renamed by Finish(); an encoder destroyed unfinished leaves
// nothing behind.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace mocapnav::render {

enum class VideoFormat { kMp4H264, kWebmVp9, kAnimatedWebp };

struct VideoSettings {
    VideoFormat format = VideoFormat::kMp4H264;
    int max_width = 0;  // > 0: frames scaled down to this width (even sides), aspect kept
    double fps = 30;
    int crf = 20;                     // x264 constant rate factor: lower is better
    std::string preset = "veryfast";  // x264 speed preset
    int threads = 0;                  // encoder threads, 0: FFmpeg decides
};

class VideoEncoder {
  public:
    // Width and height (of the frames given) must be even (yuv420p halves the chroma planes).
    VideoEncoder(const std::filesystem::path& path, int width, int height,
                 const VideoSettings& settings);
    ~VideoEncoder();
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    // Appends one frame of 8-bit sRGB pixels (3 bytes a pixel, rows from the top).
    void AddFrame(const std::uint8_t* rgb);
    // Flushes the encoder, writes the trailer and renames the file onto its target.
    void Finish();
    int frames() const;

  private:
    struct State;
    std::unique_ptr<State> state_;
};

// What a reader of the file sees: the container's frame count, size and duration.
struct VideoInfo {
    long frames = 0;
    int width = 0, height = 0;
    double duration_s = 0, fps = 0;
    std::string codec, pixel_format;
};
// Reads a video's stream information and counts its frames by demuxing every packet.
VideoInfo ProbeVideo(const std::filesystem::path& path);

}  // namespace mocapnav::render
