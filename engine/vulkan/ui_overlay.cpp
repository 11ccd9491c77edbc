#include "engine/vulkan/ui_overlay.hpp"

#include <cmath>
#include <string>
#include <utility>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "engine/vulkan/backend_impl.hpp"

namespace engine::vulkan {
namespace {

void check_imgui_vk(VkResult result) {
    if (result < 0)
        throw Error("ui overlay: a Vulkan call inside imgui_impl_vulkan failed: " + std::string(result_name(result)));
}

// The output is sRGB, so the hardware encodes what the shaders write. ImGui's colours are meant as
// display values: stored linear, they come out as intended after the encoding.
void linearise_style_colors(ImGuiStyle& style) {
    for (ImVec4& color : style.Colors) {
        color.x = std::pow(color.x, 2.2f);
        color.y = std::pow(color.y, 2.2f);
        color.z = std::pow(color.z, 2.2f);
    }
}

} // namespace

UiOverlay::Framebuffer::Framebuffer(Framebuffer&& other) noexcept { *this = std::move(other); }

UiOverlay::Framebuffer& UiOverlay::Framebuffer::operator=(Framebuffer&& other) noexcept {
    if (this != &other) {
        if (handle) vkDestroyFramebuffer(device, handle, nullptr);
        device = std::exchange(other.device, VK_NULL_HANDLE);
        handle = std::exchange(other.handle, VK_NULL_HANDLE);
        view = std::exchange(other.view, VK_NULL_HANDLE);
        extent = other.extent;
    }
    return *this;
}

UiOverlay::Framebuffer::~Framebuffer() {
    if (handle) vkDestroyFramebuffer(device, handle, nullptr);
}

UiOverlay::UiOverlay(Context& context, GLFWwindow* window, std::uint32_t frames_in_flight) : context_(context) {
    if (!ImGui::GetCurrentContext()) throw Error("ui overlay: no ImGui context (call ImGui::CreateContext first)");
    if (!window) throw Error("ui overlay: the UI needs a window (headless backends have none)");
    try {
        // LOAD and STORE, one layout throughout: the caller's barriers order it against the scene
        // passes before and the copies after.
        VkAttachmentDescription color{};
        color.format = kOutputFormat;
        color.samples = VK_SAMPLE_COUNT_1_BIT;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
        color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        color.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        const VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
        VkSubpassDescription subpass{};
        subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
        subpass.colorAttachmentCount = 1;
        subpass.pColorAttachments = &reference;
        VkRenderPassCreateInfo pass_info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
        pass_info.attachmentCount = 1;
        pass_info.pAttachments = &color;
        pass_info.subpassCount = 1;
        pass_info.pSubpasses = &subpass;
        VK_CHECK(vkCreateRenderPass(context.device, &pass_info, nullptr, &render_pass_));

        // The font atlas is ImGui's only texture: one set.
        const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
        VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        pool_info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
        pool_info.maxSets = 1;
        pool_info.poolSizeCount = 1;
        pool_info.pPoolSizes = &size;
        VK_CHECK(vkCreateDescriptorPool(context.device, &pool_info, nullptr, &descriptor_pool_));

        // Chains to the callbacks the window installed (keys, buttons, scroll), and restores them
        // on shutdown.
        if (!ImGui_ImplGlfw_InitForVulkan(window, true)) throw Error("ui overlay: ImGui's GLFW backend failed");
        glfw_ready_ = true;

        ImGui_ImplVulkan_InitInfo info{};
        info.Instance = context.instance;
        info.PhysicalDevice = context.physical_device;
        info.Device = context.device;
        info.QueueFamily = context.queue_family;
        info.Queue = context.queue;
        info.DescriptorPool = descriptor_pool_;
        info.MinImageCount = frames_in_flight < 2 ? 2 : frames_in_flight;
        info.ImageCount = info.MinImageCount;
        info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
        info.CheckVkResultFn = check_imgui_vk;
        if (!ImGui_ImplVulkan_Init(&info, render_pass_)) throw Error("ui overlay: ImGui's Vulkan backend failed");
        vulkan_ready_ = true;
        context.submit_and_wait([](VkCommandBuffer cmd) {
            if (!ImGui_ImplVulkan_CreateFontsTexture(cmd)) throw Error("ui overlay: the font atlas upload failed");
        });
        ImGui_ImplVulkan_DestroyFontUploadObjects();
        linearise_style_colors(ImGui::GetStyle());
    } catch (...) {
        destroy();
        throw;
    }
}

UiOverlay::~UiOverlay() { destroy(); }

void UiOverlay::destroy() {
    vkDeviceWaitIdle(context_.device);
    framebuffer_ = Framebuffer{};
    if (vulkan_ready_) ImGui_ImplVulkan_Shutdown();
    if (glfw_ready_) ImGui_ImplGlfw_Shutdown();
    vulkan_ready_ = glfw_ready_ = false;
    if (descriptor_pool_) vkDestroyDescriptorPool(context_.device, descriptor_pool_, nullptr);
    if (render_pass_) vkDestroyRenderPass(context_.device, render_pass_, nullptr);
    descriptor_pool_ = VK_NULL_HANDLE;
    render_pass_ = VK_NULL_HANDLE;
}

void UiOverlay::new_frame() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
}

void UiOverlay::record(VkCommandBuffer cmd, const Image& output, RetireQueue& retired) {
    ImDrawData* draw_data = ImGui::GetDrawData();
    if (!draw_data || !draw_data->Valid) return; // ImGui::Render was not called this frame
    const VkExtent2D extent = output.desc().extent;
    if (framebuffer_.view != output.view() || framebuffer_.extent.width != extent.width ||
        framebuffer_.extent.height != extent.height) {
        if (framebuffer_.handle) retired.retire(std::move(framebuffer_));
        const VkImageView view = output.view();
        VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        info.renderPass = render_pass_;
        info.attachmentCount = 1;
        info.pAttachments = &view;
        info.width = extent.width;
        info.height = extent.height;
        info.layers = 1;
        Framebuffer made;
        made.device = context_.device;
        VK_CHECK(vkCreateFramebuffer(context_.device, &info, nullptr, &made.handle));
        made.view = view;
        made.extent = extent;
        framebuffer_ = std::move(made);
    }
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = render_pass_;
    begin.framebuffer = framebuffer_.handle;
    begin.renderArea = {{0, 0}, extent};
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(draw_data, cmd);
    vkCmdEndRenderPass(cmd);
}

} // namespace engine::vulkan
