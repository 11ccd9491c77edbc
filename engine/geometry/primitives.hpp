#pragma once
// Procedural meshes the built-in scenes and the light volumes use.
#include "engine/geometry/mesh_data.hpp"

namespace engine::geometry {

MeshData make_cube(float size = 1.0f);                         // centred, 24 vertices
MeshData make_plane(float size = 10.0f, int subdivisions = 1); // in XZ, facing +Y
MeshData make_uv_sphere(float radius = 0.5f, int rings = 12, int segments = 24);
MeshData make_icosphere(float radius = 1.0f, int subdivisions = 1); // light volume for point lights
// Spot light volume: apex at the origin, square base at z = -1 spanning x, y in [-1, 1]. Scaled by
// (range * tan(half angle), range * tan(half angle), range) it contains the light's cone.
MeshData make_spot_pyramid();

} // namespace engine::geometry
