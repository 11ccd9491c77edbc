#include "engine/render/sort_key.hpp"
