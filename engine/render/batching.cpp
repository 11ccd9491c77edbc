#include "engine/render/batching.hpp"
