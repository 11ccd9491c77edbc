#pragma once
// A GLFW window for the demo. No Vulkan here: the backend makes the surface from native().
#include <cstdint>
#include <string>

struct GLFWwindow;

namespace engine::platform {

struct Extent {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
};

// True when a display can be opened (DISPLAY or WAYLAND_DISPLAY is set and GLFW initialises).
// Headless runs never touch GLFW, so CI without a display prints nothing from it.
bool display_available();

class Window {
public:
    Window(const std::string& title, Extent size);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* native() const { return window_; }
    bool should_close() const;
    void request_close();
    void poll_events();
    void wait_events(); // blocks; used while minimised (0x0) so a hidden window costs nothing
    Extent framebuffer_size() const;
    void set_size(Extent size); // asks the window system; the framebuffer follows on a later event

    // Set by GLFW's framebuffer-size callback; cleared by the reader.
    bool take_resized();

private:
    GLFWwindow* window_ = nullptr;
    bool resized_ = false;
};

} // namespace engine::platform
