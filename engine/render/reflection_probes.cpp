#include "engine/render/reflection_probes.hpp"
