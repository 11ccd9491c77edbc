#version 460
// Constant values into the four G-buffer targets (RT0..RT3): the floor of a G-buffer fill
// (yardstick.cpp), against which the G-buffer pass's cost is read.
layout(location = 0) out vec4 out_albedo;
layout(location = 1) out vec4 out_specular;
layout(location = 2) out vec4 out_normal;
layout(location = 3) out vec4 out_light;

void main() {
    out_albedo = vec4(0.5, 0.5, 0.5, 1.0);
    out_specular = vec4(0.04, 0.04, 0.04, 0.5);
    out_normal = vec4(0.5, 1.0, 0.5, 1.0);
    out_light = vec4(1.0);
}
