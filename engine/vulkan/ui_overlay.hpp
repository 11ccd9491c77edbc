#pragma once
// Internal to engine/vulkan: Dear ImGui drawn over the backend's output image. The game builds the
// UI (ImGui::NewFrame ... ImGui::Render) in its own code; this owns the two ImGui backends (GLFW
// input, Vulkan rendering) and records ImGui's draw data. imgui_impl_vulkan 1.86 renders inside a
// VkRenderPass, so this makes one that LOADs the output (kOutputFormat) and keeps its layout.
#include <cstdint>

#include "engine/vulkan/resources.hpp"

struct GLFWwindow;

namespace engine::vulkan {

class UiOverlay {
public:
    // Needs a current ImGui context (ImGui::CreateContext, by the game). `frames_in_flight`
    // vertex/index buffer sets are cycled, one per frame that draws the UI.
    UiOverlay(Context& context, GLFWwindow* window, std::uint32_t frames_in_flight);
    ~UiOverlay();
    UiOverlay(const UiOverlay&) = delete;
    UiOverlay& operator=(const UiOverlay&) = delete;

    // The backends' per-frame work; call before ImGui::NewFrame.
    void new_frame();
    // Records the current ImGui draw data over `output`, which must be in COLOR_ATTACHMENT_OPTIMAL
    // with earlier writes made visible; it is left so. A framebuffer made for an older output
    // image is retired into `retired` (a frame in flight may still use it).
    void record(VkCommandBuffer cmd, const Image& output, RetireQueue& retired);

private:
    struct Framebuffer {
        VkDevice device = VK_NULL_HANDLE;
        VkFramebuffer handle = VK_NULL_HANDLE;
        VkImageView view = VK_NULL_HANDLE; // what it was made for
        VkExtent2D extent{};
        Framebuffer() = default;
        Framebuffer(Framebuffer&& other) noexcept;
        Framebuffer& operator=(Framebuffer&& other) noexcept;
        ~Framebuffer();
    };

    Context& context_;
    VkRenderPass render_pass_ = VK_NULL_HANDLE;
    VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
    bool glfw_ready_ = false;
    bool vulkan_ready_ = false;
    Framebuffer framebuffer_;

    void destroy();
};

} // namespace engine::vulkan
