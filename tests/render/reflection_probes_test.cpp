#include <gtest/gtest.h>

#include "engine/render/reflection_probes.hpp"
