// The motions by name: speed, height, and the sinusoids and bursts that give each its character.
// Amplitudes and frequencies are typical values (docs/simulator.md), jittered per seed.
#include <algorithm>
#include <cmath>

#include "sim/random.hpp"
#include "sim/route.hpp"
#include "sim/trajectory.hpp"

namespace sextant::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
enum Channel { kX = 0, kY = 1, kZ = 2, kRoll = 3, kPitch = 4, kYaw = 5 };

// Adds amplitude·sin(2π f t + φ) with f jittered ±10 % and φ uniform, both from `random`.
void Add(MotionProfile* p, SimRandom* random, int channel, double amplitude, double frequency_hz) {
  p->channels[channel].push_back(
      {amplitude, frequency_hz * random->Uniform(0.9, 1.1), random->Uniform(0.0, 2.0 * kPi)});
}

// Walking with the sensor in hand: gait bounce at the step frequency, sway at half of it, hand
// shake and tremor above.
void Handheld(MotionProfile* p, SimRandom* r) {
  Add(p, r, kZ, 0.025, 1.8);
  Add(p, r, kX, 0.015, 0.9);
  Add(p, r, kY, 0.015, 0.9);
  for (int axis : {kX, kY, kZ}) Add(p, r, axis, 0.003, 3.0 + 1.3 * axis);
  Add(p, r, kRoll, 1.5 * kDeg, 0.9);
  Add(p, r, kRoll, 0.3 * kDeg, 6.1);
  Add(p, r, kPitch, 2.0 * kDeg, 1.8);
  Add(p, r, kPitch, 0.3 * kDeg, 5.3);
  Add(p, r, kYaw, 4.0 * kDeg, 0.23);
  Add(p, r, kYaw, 0.3 * kDeg, 4.7);
}

// Every 1.5 s after the ramp: a full yaw turn in 0.7 s (peak 2π·35/16/0.7 ≈ 19.6 rad/s ≈
// 1125 °/s), alternating direction, between roll and pitch flicks.
void Bursts(MotionProfile* p, SimRandom* r, double duration_s) {
  int n = 0;
  for (double t = p->still_s + p->ramp_s + 0.5; t + 0.8 < duration_s + 1.0; t += 1.5, ++n) {
    const double sign = (n / 2) % 2 == 0 ? 1.0 : -1.0;
    switch (n % 4) {
      case 0:
      case 2:
        p->bursts.push_back({kYaw - 3, true, t, 0.7, sign * 2.0 * kPi});
        break;
      case 1:
        p->bursts.push_back({kRoll - 3, false, t, 0.3, r->Uniform(0.7, 0.9) * sign});
        break;
      default:
        p->bursts.push_back({kPitch - 3, false, t, 0.3, r->Uniform(0.4, 0.5) * sign});
        break;
    }
  }
}

void Vehicle(MotionProfile* p, SimRandom* r) {
  Add(p, r, kZ, 0.01, 1.3);     // suspension
  Add(p, r, kZ, 0.0005, 15.0);  // engine and road vibration
  Add(p, r, kRoll, 0.5 * kDeg, 0.7);
  Add(p, r, kPitch, 0.6 * kDeg, 1.1);
  Add(p, r, kYaw, 0.3 * kDeg, 0.4);
}

void Drone(MotionProfile* p, SimRandom* r) {
  Add(p, r, kZ, 0.3, 0.08);
  Add(p, r, kX, 0.2, 0.11);
  Add(p, r, kY, 0.2, 0.13);
  Add(p, r, kRoll, 4.0 * kDeg, 0.3);
  Add(p, r, kPitch, 4.0 * kDeg, 0.37);
  Add(p, r, kYaw, 15.0 * kDeg, 0.05);
  Add(p, r, kRoll, 0.1 * kDeg, 9.0);  // propeller vibration
  Add(p, r, kPitch, 0.1 * kDeg, 9.0);
}

}  // namespace

std::vector<std::string> MotionNames() { return {"static", "handheld", "aggressive", "vehicle", "drone"}; }

Result<MotionProfile> MakeMotionProfile(std::string_view name, const SceneRoute& route,
                                        double duration_s, std::uint64_t seed) {
  MotionProfile p;
  p.name = std::string(name);
  SimRandom random(DeriveSeed(seed, 0x3071));
  const double lap = RoutePath(route).length();
  // Exactly the plain draw for a start anywhere (x 1 + 0): the other scenes' sequences stay.
  p.start_arc_length = route.start_from * lap + random.Uniform(0.0, lap) * (route.start_to - route.start_from);
  const double headroom = route.ceiling_height;
  if (name == "static") {
    p.height = std::min(1.3, 0.6 * headroom);
  } else if (name == "handheld" || name == "aggressive") {
    p.speed = 1.2;
    p.height = std::min(1.3, 0.6 * headroom);
    Handheld(&p, &random);
    if (name == "aggressive") Bursts(&p, &random, duration_s);
  } else if (name == "vehicle") {
    p.speed = 10.0;
    p.height = std::min(1.6, 0.6 * headroom);
    p.ramp_s = 4.0;
    Vehicle(&p, &random);
  } else if (name == "drone") {
    p.speed = 3.0;
    p.height = std::min(10.0, 0.6 * headroom);
    p.ramp_s = 3.0;
    Drone(&p, &random);
  } else {
    std::string names;
    for (const auto& n : MotionNames()) names += (names.empty() ? "" : ", ") + n;
    return Status(StatusCode::kInvalidArgument, "unknown motion '" + std::string(name) + "' (known: " + names + ")");
  }
  p.speed = std::min(p.speed, route.max_speed);
  return p;
}

}  // namespace sextant::sim
