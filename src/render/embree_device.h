#pragma once
// Owning handles for Embree 3 objects. The device's error callback records the first error
// (an exception must not cross Embree's C interface); Check() turns it into an InternalError
// naming the call that failed, so no Embree failure passes silently.

#include <memory>
#include <mutex>
#include <string>

#include <embree3/rtcore.h>

namespace mocapnav::render {

class EmbreeDevice {
  public:
    EmbreeDevice();
    ~EmbreeDevice();
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;

    RTCDevice get() const { return device_; }
    // Throws core::InternalError when Embree reported an error since the last check.
    void Check(const char* what) const;

  private:
    static void OnError(void* self, RTCError code, const char* message);
    RTCDevice device_ = nullptr;
    mutable std::mutex mutex_;
    mutable std::string error_;
};

// Move-only owners of one reference to a scene or a geometry.
class SceneHandle {
  public:
    SceneHandle() = default;
    explicit SceneHandle(RTCScene s) : scene_(s) {}
    ~SceneHandle() { Reset(); }
    SceneHandle(SceneHandle&& o) noexcept : scene_(o.scene_) { o.scene_ = nullptr; }
    SceneHandle& operator=(SceneHandle&& o) noexcept;
    SceneHandle(const SceneHandle&) = delete;
    SceneHandle& operator=(const SceneHandle&) = delete;
    RTCScene get() const { return scene_; }
    void Reset();

  private:
    RTCScene scene_ = nullptr;
};

class GeometryHandle {
  public:
    GeometryHandle() = default;
    explicit GeometryHandle(RTCGeometry g) : geometry_(g) {}
    ~GeometryHandle() { Reset(); }
    GeometryHandle(GeometryHandle&& o) noexcept : geometry_(o.geometry_) { o.geometry_ = nullptr; }
    GeometryHandle& operator=(GeometryHandle&& o) noexcept;
    GeometryHandle(const GeometryHandle&) = delete;
    GeometryHandle& operator=(const GeometryHandle&) = delete;
    RTCGeometry get() const { return geometry_; }
    void Reset();

  private:
    RTCGeometry geometry_ = nullptr;
};

}  // namespace mocapnav::render
