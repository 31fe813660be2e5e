#pragma once
// What the cached renderer keeps between the frames of one world: the static lighting cache,
// built on the first frame that needs it and rebuilt only when the lighting changes.

#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace mocapnav::render {

class RenderWorld;
class StaticLightingCache;
struct RenderSettings;
struct StaticFrame;

class RenderCache {
  public:
    RenderCache();
    ~RenderCache();
    RenderCache(const RenderCache&) = delete;
    RenderCache& operator=(const RenderCache&) = delete;

    // The static lighting of `world` under `settings`, built now (adding its seconds to
    // `build_s`) unless the last one built matches.
    const StaticLightingCache& Lighting(const RenderWorld& world, const RenderSettings& settings,
                                        double* build_s);

    // The static frame of a fixed camera (`key` names the camera and settings): the one held
    // when it matches, else one built now by `build` (replacing it).
    const StaticFrame* FixedCamera(const std::string& key,
                                   const std::function<std::unique_ptr<StaticFrame>()>& build);

  private:
    std::mutex mutex_;
    std::unique_ptr<StaticLightingCache> lighting_;
    std::unique_ptr<StaticFrame> frame_;
};

}  // namespace mocapnav::render
