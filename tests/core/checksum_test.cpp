#include "selfmodel/core/checksum.hpp"

#include <gtest/gtest.h>

TEST(Crc32, KnownVector) {
  EXPECT_EQ(selfmodel::crc32(std::string_view("123456789")), 0xCBF43926u);
  EXPECT_EQ(selfmodel::crc32(std::string_view("")), 0u);
}

TEST(Crc32, IncrementalEqualsWhole) {
  const std::string_view a("hello "), b("world");
  EXPECT_EQ(selfmodel::crc32(b, selfmodel::crc32(a)),
            selfmodel::crc32(std::string_view("hello world")));
}
