// Frame plans: patterns, ranges, shards, counts.
#include "cli/frame_plan.hpp"
#include "test_support.hpp"

using namespace quatray;

TEST_CASE("Frame patterns: # runs and printf %0Nd", "[frames]") {
  std::string error;
  CHECK(FramePattern::parse("out/x/frame_####.png", &error)->path(12) == "out/x/frame_0012.png");
  CHECK(FramePattern::parse("f_%04d.png", &error)->path(7) == "f_0007.png");
  CHECK(FramePattern::parse("f_%d.png", &error)->path(123) == "f_123.png");
  CHECK(FramePattern::parse("f#.png", &error)->path(123) == "f123.png");
  CHECK(FramePattern::parse("100%%_#.png", &error)->path(3) == "100%_3.png");
  CHECK_FALSE(FramePattern::parse("out/x.png", &error).has_value());
  CHECK(error.find("every frame would be the same file") != std::string::npos);
  CHECK_FALSE(FramePattern::parse("a_##_b_%03d.png", &error).has_value());
  CHECK(error.find("more than one") != std::string::npos);
}

TEST_CASE("Frame ranges (--frames) and shards (--shard) parse", "[frames]") {
  CHECK(parse_frame_range("2-4")->first == 2);
  CHECK(parse_frame_range("2-4")->last == 4);
  CHECK(parse_frame_range("7")->last == 7);
  CHECK_FALSE(parse_frame_range("4-2"));
  CHECK_FALSE(parse_frame_range("-1"));
  CHECK_FALSE(parse_frame_range("a-b"));
  CHECK(parse_shard("0/3")->count == 3);
  CHECK_FALSE(parse_shard("3/3"));
  CHECK_FALSE(parse_shard("1/0"));
  CHECK_FALSE(parse_shard("x"));
}

TEST_CASE("Shards partition the frames: each exactly once", "[frames][shard]") {
  for (int n = 1; n <= 7; ++n) {
    std::vector<int> seen(50, 0);
    for (int i = 0; i < n; ++i)
      for (int f : FrameList({3, 44}, {i, n})) ++seen[f];
    for (int f = 0; f < 50; ++f) REQUIRE(seen[f] == (f >= 3 && f <= 44 ? 1 : 0));
  }
}

TEST_CASE("An animation of d seconds at fps has round(d · fps) frames", "[frames]") {
  CHECK(frame_count(4, 24) == 96);
  CHECK(frame_count(1, 29.97) == 30);
  CHECK(frame_count(0.01, 24) == 1);
}
