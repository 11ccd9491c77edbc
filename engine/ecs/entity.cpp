#include "engine/ecs/entity.hpp"

namespace engine::ecs {

std::string to_string(Entity entity) {
    if (entity.is_null()) return "null";
    return std::to_string(entity.index) + "v" + std::to_string(entity.generation);
}

} // namespace engine::ecs
