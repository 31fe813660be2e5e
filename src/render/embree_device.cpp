#include "render/embree_device.h"

#include <fmt/format.h>

#include "core/error.h"

namespace mocapnav::render {
namespace {

const char* ErrorName(RTCError code) {
    switch (code) {
        case RTC_ERROR_NONE:
            return "none";
        case RTC_ERROR_UNKNOWN:
            return "unknown";
        case RTC_ERROR_INVALID_ARGUMENT:
            return "invalid argument";
        case RTC_ERROR_INVALID_OPERATION:
            return "invalid operation";
        case RTC_ERROR_OUT_OF_MEMORY:
            return "out of memory";
        case RTC_ERROR_UNSUPPORTED_CPU:
            return "unsupported CPU";
        case RTC_ERROR_CANCELLED:
            return "cancelled";
    }
    return "unrecognised";
}

}  // namespace

EmbreeDevice::EmbreeDevice(EmbreeIsa isa) : isa_(isa) {
    // Tasking stays Embree's default, through the caller's TBB arena, so rendering shares
    // the threads of the rest of the program instead of oversubscribing them. The ISA is
    // always named: Embree would otherwise fall back silently to one the CPU has.
    if (!CpuSupports(isa)) {
        throw core::InputError(
            fmt::format("Embree ISA {}: this CPU cannot run its kernels", IsaName(isa)));
    }
    const std::string config = fmt::format("isa={}", IsaName(isa));
    device_ = rtcNewDevice(config.c_str());
    if (!device_) {
        throw core::InternalError(fmt::format("Embree: cannot create a device with '{}' ({})",
                                              config, ErrorName(rtcGetDeviceError(nullptr))));
    }
    rtcSetDeviceErrorFunction(device_, &EmbreeDevice::OnError, this);
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

void EmbreeDevice::OnError(void* self, RTCError code, const char* message) {
    auto* d = static_cast<EmbreeDevice*>(self);
    std::lock_guard<std::mutex> lock(d->mutex_);
    if (d->error_.empty()) {
        d->error_ = fmt::format("{} ({})", message ? message : "", ErrorName(code));
    }
}

void EmbreeDevice::Check(const char* what) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (error_.empty()) return;
    const std::string message = std::move(error_);
    error_.clear();
    throw core::InternalError(fmt::format("Embree error in {}: {}", what, message));
}

}  // namespace mocapnav::render
