#version 460
// The forward path's depth-normals pre-pass for ambient occlusion (features/ambient_occlusion.cpp):
// forward.vert's world normal, stored as the G-buffer's RT2 stores it (n * 0.5 + 0.5).
layout(location = 1) in vec3 in_world_normal;
layout(location = 0) out vec4 out_normal;

void main() { out_normal = vec4(normalize(in_world_normal) * 0.5 + 0.5, 1.0); }
