#pragma once
// Internal to the media module: FFmpeg's error codes as text, for dv::Error messages.

#include <string>

extern "C" {
#include <libavutil/error.h>
}

namespace dv::media {

inline std::string avError(int code)
{
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, buf, sizeof buf);
    return buf;
}

} // namespace dv::media
