#pragma once
// Name: what an entity is called, as a glTF node's "name" (the loader reads it, the writer writes
// it, the editor's hierarchy shows and renames it). Names need not be unique; the editor finds
// the first entity of a name.
#include <string>

namespace engine::scene {

struct Name {
    std::string text;
};

} // namespace engine::scene
