#version 460
// A constant colour into one target: the floor a full-screen pass costs (yardstick.cpp). Its
// alpha is one half, so the blended yardstick blends.
layout(location = 0) out vec4 out_color;

void main() { out_color = vec4(0.25, 0.5, 0.75, 0.5); }
