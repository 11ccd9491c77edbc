#include <gtest/gtest.h>

#include "engine/render/sort_key.hpp"
