// A reflection probe capture's last pass: its HDR colour blitted into the face's layer (mip 0) of
// the probe's captured cube, mirrored left to right (the face's camera is a normal one; a cube's
// faces are seen from inside: render/probe_capture.hpp). A capture is not shown, read back or
// presented.
#include "engine/render/probe_capture.hpp"
#include "engine/vulkan/features/features.hpp"

namespace engine::vulkan {

void add_probe_face_copy(FrameBuilder& frame) {
    if (!frame.setup().probe_face) return;
    const FrameSetup::ProbeFace target = *frame.setup().probe_face;
    const ImportedState rest{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                             VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT};
    const ResourceId cube =
        frame.graph().import("probe " + std::to_string(target.slot) + " captured cube", target.cube, kEnvironmentFormat,
                             {target.resolution, target.resolution}, rest, rest, render::kCubeFaces);
    Access face = transfer_dst(cube);
    face.first_layer = target.face;
    face.layer_count = 1;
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
