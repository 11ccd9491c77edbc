# engine_geometry: CPU meshes with no dependency beyond GLM and engine_core: the 48-byte Vertex,
# MeshData, the MeshLibrary that scenes and the backend index, procedural primitives (the light
# volumes among them) and tangent generation. The frontend links only this of the asset side, so
# it and its tests never pull in tinygltf, Draco or JSON.
add_library(engine_geometry STATIC
  mesh_data.cpp
  primitives.cpp
  tangents.cpp
)
target_link_libraries(engine_geometry PUBLIC engine_core glm::glm)
