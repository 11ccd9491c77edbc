#include "engine/platform/window.hpp"

#include <array>
#include <cstdlib>
#include <utility>

#include <GLFW/glfw3.h>

#include "engine/core/error.hpp"

namespace engine::platform {
namespace {

bool g_glfw_initialised = false;

bool ensure_glfw() {
    if (!g_glfw_initialised) g_glfw_initialised = glfwInit() == GLFW_TRUE;
    return g_glfw_initialised;
}

struct KeyInfo {
    Key key;
    int glfw;
    std::string_view name;
};
constexpr std::array<KeyInfo, static_cast<std::size_t>(Key::Count)> kKeys = {{
    {Key::W, GLFW_KEY_W, "W"},
    {Key::A, GLFW_KEY_A, "A"},
    {Key::S, GLFW_KEY_S, "S"},
    {Key::D, GLFW_KEY_D, "D"},
    {Key::Q, GLFW_KEY_Q, "Q"},
    {Key::E, GLFW_KEY_E, "E"},
    {Key::H, GLFW_KEY_H, "H"},
    {Key::R, GLFW_KEY_R, "R"},
    {Key::V, GLFW_KEY_V, "V"},
    {Key::Tab, GLFW_KEY_TAB, "Tab"},
    {Key::Escape, GLFW_KEY_ESCAPE, "Escape"},
    {Key::LeftShift, GLFW_KEY_LEFT_SHIFT, "LeftShift"},
    {Key::RightShift, GLFW_KEY_RIGHT_SHIFT, "RightShift"},
    {Key::F1, GLFW_KEY_F1, "F1"},
    {Key::F2, GLFW_KEY_F2, "F2"},
    {Key::F3, GLFW_KEY_F3, "F3"},
    {Key::F4, GLFW_KEY_F4, "F4"},
    {Key::F5, GLFW_KEY_F5, "F5"},
    {Key::F6, GLFW_KEY_F6, "F6"},
    {Key::F7, GLFW_KEY_F7, "F7"},
    {Key::F8, GLFW_KEY_F8, "F8"},
    {Key::F9, GLFW_KEY_F9, "F9"},
    {Key::F10, GLFW_KEY_F10, "F10"},
    {Key::F11, GLFW_KEY_F11, "F11"},
    {Key::F12, GLFW_KEY_F12, "F12"},
}};

Window& owner(GLFWwindow* w) { return *static_cast<Window*>(glfwGetWindowUserPointer(w)); }

} // namespace

std::string_view key_name(Key key) {
    for (const KeyInfo& info : kKeys) {
        if (info.key == key) return info.name;
    }
    return "?";
}

std::optional<Key> parse_key(std::string_view name) {
    for (const KeyInfo& info : kKeys) {
        if (info.name == name) return info.key;
    }
    return std::nullopt;
}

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
    // These are installed before any UI library's: Dear ImGui's GLFW backend chains to them.
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) { owner(w).resized_ = true; });
    glfwSetWindowIconifyCallback(window_, [](GLFWwindow* w, int iconified) {
        owner(w).minimised_ = iconified == GLFW_TRUE;
        owner(w).resized_ = true;
    });
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int glfw_key, int, int action, int) {
        if (action == GLFW_REPEAT) return;
        for (const KeyInfo& info : kKeys) {
            if (info.glfw != glfw_key) continue;
            InputFrame& input = owner(w).input_;
            input.held[static_cast<std::size_t>(info.key)] = action == GLFW_PRESS;
            if (action == GLFW_PRESS) input.pressed.push_back(info.key);
        }
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
        if (button == GLFW_MOUSE_BUTTON_RIGHT) owner(w).input_.right_button = action == GLFW_PRESS;
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
        Window& window = owner(w);
        if (window.have_cursor_) {
            window.input_.cursor_dx += x - window.cursor_x_;
            window.input_.cursor_dy += y - window.cursor_y_;
        }
        window.have_cursor_ = true;
        window.cursor_x_ = x;
        window.cursor_y_ = y;
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double y) { owner(w).input_.scroll += y; });
}

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
}

bool Window::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void Window::request_close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::poll_events() { glfwPollEvents(); }
void Window::wait_events() { glfwWaitEventsTimeout(0.1); }

Extent Window::framebuffer_size() const {
    if (minimised_) return {0, 0};
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {static_cast<std::uint32_t>(w < 0 ? 0 : w), static_cast<std::uint32_t>(h < 0 ? 0 : h)};
}

void Window::set_size(Extent size) {
    glfwSetWindowSize(window_, static_cast<int>(size.width), static_cast<int>(size.height));
}

void Window::minimise() {
    minimised_ = true; // at once: without a window manager (Xvfb) no iconify event ever comes
    glfwIconifyWindow(window_);
}

void Window::restore() {
    minimised_ = false;
    resized_ = true;
    glfwRestoreWindow(window_);
}

bool Window::take_resized() {
    const bool was = resized_;
    resized_ = false;
    return was;
}

InputFrame Window::take_input() {
    InputFrame taken = input_;
    input_.pressed.clear();
    input_.cursor_dx = input_.cursor_dy = 0.0;
    input_.scroll = 0.0;
    return taken;
}

} // namespace engine::platform
