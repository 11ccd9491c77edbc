#include <gtest/gtest.h>

#include "engine/render/culling.hpp"
