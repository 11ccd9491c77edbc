#include "engine/render/culling.hpp"
