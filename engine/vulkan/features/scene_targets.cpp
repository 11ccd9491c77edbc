// The images every camera frame draws into: the sRGB output (what is presented, captured and
// written to PNG: kept, so the passes that make it are never culled), the depth + stencil, and
// in HDR the RGBA16F (or R11G11B10F) scene colour, which is also the deferred light buffer.
#include "engine/vulkan/features/features.hpp"

namespace engine::vulkan {

void add_scene_targets(FrameBuilder& frame) {
    const ResourceId output = frame.create({"output (sRGB)", kOutputFormat}, std::string(board::kOutput));
    frame.graph().keep(output);
    frame.create({"depth + stencil", frame.setup().depth_stencil_format}, std::string(board::kDepth));
    if (frame.hdr()) frame.create({"HDR colour / RT3 (HDR)", frame.setup().hdr_format}, std::string(board::kHdrColor));
}

} // namespace engine::vulkan
