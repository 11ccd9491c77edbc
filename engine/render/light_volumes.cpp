#include "engine/render/light_volumes.hpp"
