#pragma once
// A GLFW window for the demo. No Vulkan here: the backend makes the surface from native().
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

struct GLFWwindow;

namespace engine::platform {

struct Extent {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
};

// True when a display can be opened (DISPLAY or WAYLAND_DISPLAY is set and GLFW initialises).
// Headless runs never touch GLFW, so CI without a display prints nothing from it.
bool display_available();

// The keys the demo reacts to, independent of GLFW's codes so game code (and scripted runs that
// inject key presses) never needs GLFW.
enum class Key : std::uint8_t {
    W,
    A,
    S,
    D,
    Q,
    E,
    H,
    R,
    V,
    Tab,
    Escape,
    LeftShift,
    RightShift,
    F1,
    F2,
    F3,
    F4,
    F5,
    F6,
    F7,
    F8,
    F9,
    F10,
    F11,
    F12,
    Count
};
// "W", "F12", "Escape", "Tab", ... (what --script uses); parse_key is its inverse.
std::string_view key_name(Key key);
std::optional<Key> parse_key(std::string_view name);

// What the mouse and keyboard did since the last take_input(): presses in order, plus the state
// held now (for the fly camera).
struct InputFrame {
    std::vector<Key> pressed;
    bool held[static_cast<std::size_t>(Key::Count)] = {};
    bool right_button = false;
    double cursor_dx = 0.0, cursor_dy = 0.0; // pixels moved
    double scroll = 0.0;                     // wheel steps (positive: away from the user)

    bool is_held(Key key) const { return held[static_cast<std::size_t>(key)]; }
};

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
    // 0x0 while the window is minimised, on every platform (GLFW says so on Windows only): a
    // minimised window has nothing to draw into, and the renderer skips its frames.
    Extent framebuffer_size() const;
    void set_size(Extent size); // asks the window system; the framebuffer follows on a later event
    void minimise();            // iconifies; framebuffer_size() is 0x0 until restore()
    void restore();             // back from minimised (marks the window resized)

    // Set by GLFW's framebuffer-size callback; cleared by the reader.
    bool take_resized();
    // The input gathered by the callbacks since the last call (presses, motion, scroll are reset).
    // Escape is not handled here: the game decides what a key does.
    InputFrame take_input();

private:
    GLFWwindow* window_ = nullptr;
    bool resized_ = false;
    bool minimised_ = false; // by minimise() or the window manager (GLFW's iconify callback)
    InputFrame input_;
    bool have_cursor_ = false;
    double cursor_x_ = 0.0, cursor_y_ = 0.0;
};

} // namespace engine::platform
