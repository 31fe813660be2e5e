#pragma once
// FFmpeg's error codes as text (internal to render/'s libav users).

#include <string>

extern "C" {
#include <libavutil/error.h>
}

namespace mocapnav::render {

inline std::string AvError(int code) {
    char buffer[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, buffer, sizeof(buffer));
    return buffer;
}

}  // namespace mocapnav::render
