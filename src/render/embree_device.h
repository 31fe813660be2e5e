#pragma once
// Owning handles for Embree 3 objects. The device's error callback records the first error
// (an exception must not cross Embree's C interface); Check() turns it into an InternalError
// naming the call that failed, so no Embree failure passes silently.

#include <memory>
#include <mutex>
#include <string>

#include <embree3/rtcore.h>

#include "render/embree_isa.h"

namespace mocapnav::render {

class EmbreeDevice {
  public:
    // A device running `isa`'s kernels; the default resolves MOCAPNAV_EMBREE_ISA, else the
    // best ISA of this CPU. Throws core::InputError for an ISA the CPU lacks.
    explicit EmbreeDevice(EmbreeIsa isa = ResolveIsa(""));
    ~EmbreeDevice();
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;

    RTCDevice get() const { return device_; }
    EmbreeIsa isa() const { return isa_; }
    // Throws core::InternalError when Embree reported an error since the last check.
    void Check(const char* what) const;

  private:
    static void OnError(void* self, RTCError code, const char* message);
    RTCDevice device_ = nullptr;
    EmbreeIsa isa_;
    mutable std::mutex mutex_;
    mutable std::string error_;
};

// Move-only owner of one reference to an Embree object (scene or geometry).
template <typename Handle, void (*Release)(Handle)>
class EmbreeRef {
  public:
    EmbreeRef() = default;
    explicit EmbreeRef(Handle h) : handle_(h) {}
    ~EmbreeRef() { Reset(); }
    EmbreeRef(EmbreeRef&& o) noexcept : handle_(o.handle_) { o.handle_ = nullptr; }
    EmbreeRef& operator=(EmbreeRef&& o) noexcept {
        if (this != &o) {
            Reset();
            handle_ = o.handle_;
            o.handle_ = nullptr;
        }
        return *this;
    }
    EmbreeRef(const EmbreeRef&) = delete;
    EmbreeRef& operator=(const EmbreeRef&) = delete;
    Handle get() const { return handle_; }
    void Reset() {
        if (handle_) Release(handle_);
        handle_ = nullptr;
    }

  private:
    Handle handle_ = nullptr;
};

using SceneHandle = EmbreeRef<RTCScene, rtcReleaseScene>;
using GeometryHandle = EmbreeRef<RTCGeometry, rtcReleaseGeometry>;

}  // namespace mocapnav::render
