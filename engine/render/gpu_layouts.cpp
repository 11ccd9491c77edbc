#include "engine/render/gpu_layouts.hpp"

#include <glm/geometric.hpp>

namespace engine::render {

glm::mat4 model_matrix(const ObjectGpu& object) {
    glm::mat4 m(1.0f);
    for (int row = 0; row < 3; ++row) {
        for (int column = 0; column < 4; ++column) m[column][row] = object.model_rows[row][column];
    }
    return m;
}

glm::mat3 normal_matrix(const ObjectGpu& object) {
    const glm::mat4 m = model_matrix(object);
    const glm::vec3 a0(m[0]), a1(m[1]), a2(m[2]);
    const glm::mat3 cofactor(glm::cross(a1, a2), glm::cross(a2, a0), glm::cross(a0, a1));
    return glm::dot(a0, cofactor[0]) < 0.0f ? -cofactor : cofactor;
}

} // namespace engine::render
