// The 10-million-triangle tank builds a RayScene and traces rays (issue 10's scale target).
// Skipped under AddressSanitizer (whose allocator and shadow memory make it minutes long) and
// when the environment sets RV_LARGE_TESTS=0.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "rv/geometry/ray_scene.hpp"
#include "rv/geometry/tank_model.hpp"

namespace rv::geometry {
namespace {

// GCC defines __SANITIZE_ADDRESS__ under -fsanitize=address; Clang reports it through
// __has_feature (the project's RV_SANITIZE builds add -fsanitize=address,undefined).
#if defined(__SANITIZE_ADDRESS__)
#define RV_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RV_TEST_ASAN 1
#endif
#endif
#if defined(RV_TEST_ASAN)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

bool large_tests_wanted() {
  const char* v = std::getenv("RV_LARGE_TESTS");
  return !kSanitized && !(v && std::string(v) == "0");
}

TEST_CASE("10 million triangles: the tank builds a RayScene and traces 1000 rays" *
          doctest::skip(!large_tests_wanted())) {
  const Mesh tank = make_tank_model({.subdivisions = tank_subdivisions_for(10'000'000)});
  REQUIRE(tank.triangle_count() >= 10'000'000);
  const RayScene scene(tank);
  CHECK(scene.degenerate_triangle_count() == 0);
  // 1000 rays from 15 m away at the turret's centre (x −0.35, y 0, z 2.0 m) from above the
  // horizon: every one must hit the vehicle from outside.
  std::mt19937_64 rng(1);
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const Vec3 aim{-0.35, 0.0, 2.0};
  int hits = 0, outward = 0;
  for (int i = 0; i < 1000; ++i) {
    const double z = 0.2 + 0.8 * uniform(), phi = 6.283185307179586 * uniform();
    const Vec3 o =
        aim +
        Vec3{std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi), z} * 15.0;
    const Vec3 d = normalized(aim - o);
    const RayHit h = scene.intersect(o, d, 0.0, INFINITY);
    hits += h.hit;
    outward += h.hit && dot(h.geometric_normal, d) < 0.0;
    if (h.hit)
      CHECK(scene.occluded(o, d, 0.0, h.t + 1e-3));
  }
  CHECK(hits == 1000);
  CHECK(outward == 1000);
}

}  // namespace
}  // namespace rv::geometry
