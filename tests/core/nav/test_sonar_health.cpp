// A stuck sonar disc is found and ignored; a good one never is.
#include <random>

#include "core/nav/sonar_health.h"
#include "tests/support/catch.h"

using namespace safepath;

TEST_CASE("A disc stuck below the blanking distance is dead after 2 s, standing still or not", "[core][sonar_health]") {
  SonarHealth<16> health;
  health.configure(SonarHealthConfig{});
  std::uint64_t t = 0;
  for (; t < 1900000; t += 100000) health.observe(3, 0.0, false, t, 1.0, 1.0, 0.0);
  CHECK_FALSE(health.dead(3));
  for (; t <= 2100000; t += 100000) health.observe(3, 0.0, false, t, 1.0, 1.0, 0.0);
  CHECK(health.dead(3));
  CHECK(health.dead_mask() == (1u << 3));
  // Readings that vary again bring it back.
  for (int k = 0; k < 5; ++k) health.observe(3, 800.0 + 30.0 * k, false, t += 100000, 1.0, 1.0, 0.0);
  CHECK_FALSE(health.dead(3));
}

TEST_CASE("A constant echo while the robot turns 45 degrees or drives 0.5 m is a stuck disc, standing still it is not",
          "[core][sonar_health]") {
  for (const int motion : {0, 1, 2}) {
    SonarHealth<16> health;
    health.configure(SonarHealthConfig{});
    for (std::uint64_t t = 0; t <= 6000000; t += 100000) {
      const double s = static_cast<double>(t) * 1e-6;
      const double heading = motion == 1 ? 0.2 * s : 0.0;  // 69 degrees in 6 s
      const double x = motion == 2 ? 0.1 * s : 0.0;        // 0.6 m in 6 s
      health.observe(5, 1234.0, false, t, x, 0.0, heading);
    }
    INFO("motion " << motion);
    CHECK(health.dead(5) == (motion != 0));
  }
}

TEST_CASE("Real noisy readings, no-echo readings and slowly changing ranges never kill a disc",
          "[core][sonar_health]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-10.0, 10.0);
  SonarHealth<16> health;
  health.configure(SonarHealthConfig{});
  for (std::uint64_t t = 0; t <= 60000000; t += 100000) {
    const double s = static_cast<double>(t) * 1e-6;
    health.observe(0, 900.0 + noise(rng), false, t, 0.0, 0.0, 0.3 * s);    // a wall, robot turning
    health.observe(1, 5000.0, true, t, 0.0, 0.0, 0.3 * s);                 // open space: no echo
    health.observe(2, 150.0 + noise(rng) * 0.3, false, t, 0.0, 0.0, 0.0);  // close to a wall, standing
  }
  CHECK(health.dead_mask() == 0);
}
