// A reflection probe capture's last pass: its HDR colour blitted into the face's layer (mip 0) of
// the probe's captured cube, mirrored left to right (the face's camera is a normal one; a cube's
// faces are seen from inside: render/probe_capture.hpp). A capture is not shown, read back or
// presented. The cube is imported at rest with every mip, so only that face's mip 0 moves (the
// prefilter makes the other mips from it).
#include "engine/render/probe_capture.hpp"
#include "engine/vulkan/features/features.hpp"

namespace engine::vulkan {

void add_probe_face_copy(FrameBuilder& frame) {
    if (!frame.setup().probe_face) return;
    const FrameSetup::ProbeFace target = *frame.setup().probe_face;
    const ResourceId cube = frame.graph().import("probe " + std::to_string(target.slot) + " captured cube", target.cube,
                                                 kEnvironmentFormat, {target.resolution, target.resolution},
                                                 kEnvironmentRest, kEnvironmentRest, render::kCubeFaces, target.mips);
    const Access face = transfer_dst(cube).mips(0).layers(target.face);
    const ResourceId source = frame.board().get(board::kHdrColor);
    const auto size = static_cast<std::int32_t>(target.resolution);
    frame.add_pass({.name = "probe face", .accesses = {transfer_src(source), face}, .renders = false},
                   [source, cube, target, size](PassRecording& pass) {
                       VkImageBlit blit{};
                       blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                       blit.srcOffsets[0] = {size, 0, 0};
                       blit.srcOffsets[1] = {0, size, 1};
                       blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, target.face, 1};
                       blit.dstOffsets[1] = {size, size, 1};
                       vkCmdBlitImage(pass.cmd, pass.graph.handle(source), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                      pass.graph.handle(cube), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit,
                                      VK_FILTER_NEAREST);
                   });
}

} // namespace engine::vulkan
