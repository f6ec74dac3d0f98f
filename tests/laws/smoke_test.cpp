#include "engine/step.hpp"
#include <gtest/gtest.h>
TEST(Smoke, Builds) { adem::World w; EXPECT_TRUE(w.balls.empty()); }
