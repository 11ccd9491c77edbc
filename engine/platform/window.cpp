#include "engine/platform/window.hpp"

#include <cstdlib>
#include <stdexcept>

#include <GLFW/glfw3.h>

#include "engine/core/error.hpp"

namespace engine::platform {
namespace {

bool g_glfw_initialised = false;

bool ensure_glfw() {
    if (!g_glfw_initialised) g_glfw_initialised = glfwInit() == GLFW_TRUE;
    return g_glfw_initialised;
}

} // namespace

bool display_available() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    const bool has_display = (x11 && *x11) || (wayland && *wayland);
    return has_display && ensure_glfw();
}

Window::Window(const std::string& title, Extent size) {
    if (!ensure_glfw()) throw Error("window: GLFW could not initialise (is a display available?)");
    if (!glfwVulkanSupported()) throw Error("window: GLFW found no Vulkan loader for window surfaces");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ =
        glfwCreateWindow(static_cast<int>(size.width), static_cast<int>(size.height), title.c_str(), nullptr, nullptr);
    if (!window_)
        throw Error("window: glfwCreateWindow failed for a " + std::to_string(size.width) + "x" +
                    std::to_string(size.height) + " window");
    glfwSetWindowUserPointer(window_, this);
    glfwSetFramebufferSizeCallback(
        window_, [](GLFWwindow* w, int, int) { static_cast<Window*>(glfwGetWindowUserPointer(w))->resized_ = true; });
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
        if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) glfwSetWindowShouldClose(w, GLFW_TRUE);
    });
}

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
}

bool Window::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void Window::request_close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::poll_events() { glfwPollEvents(); }
void Window::wait_events() { glfwWaitEventsTimeout(0.1); }

Extent Window::framebuffer_size() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {static_cast<std::uint32_t>(w < 0 ? 0 : w), static_cast<std::uint32_t>(h < 0 ? 0 : h)};
}

void Window::set_size(Extent size) {
    glfwSetWindowSize(window_, static_cast<int>(size.width), static_cast<int>(size.height));
}

bool Window::take_resized() {
    const bool was = resized_;
    resized_ = false;
    return was;
}

} // namespace engine::platform
