add_library(engine_platform window.cpp)
target_link_libraries(engine_platform PUBLIC engine_core PRIVATE glfw)
