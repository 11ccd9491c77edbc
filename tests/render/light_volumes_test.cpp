#include <gtest/gtest.h>

#include "engine/render/light_volumes.hpp"
