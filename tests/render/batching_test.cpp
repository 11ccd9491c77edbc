#include <gtest/gtest.h>

#include "engine/render/batching.hpp"
