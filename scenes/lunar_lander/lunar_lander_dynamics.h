#pragma once
// LunarLander's step arithmetic without Box2D: the state vector, the shaping, the engines' impulse
// geometry and the wind, in double precision as Gymnasium computes them.

#include <array>

#include "scenes/lunar_lander/lunar_lander_world.h"

namespace dojo::scenes::lunar {

/// Gymnasium's 8-number state in double: (x, y) relative to the pad, (vx, vy) scaled, angle,
/// scaled angular velocity, leg contacts (legs[0], legs[1]). The observation is its float32 copy.
using StateVector = std::array<double, 8>;

/// The state vector of a lander state and the two contact flags.
StateVector stateVector(const LanderBodyState& lander, bool leg0Contact, bool leg1Contact);

/// The terrain from its 12 drawn heights: heights 3…7 become the pad's H/4, then
/// smooth_y[i] = 0.33·(h[i−1] + h[i] + h[i+1]) with h[−1] = h[11] (0.33, not 1/3, as Gymnasium).
std::array<double, kChunks> smoothTerrain(std::array<double, kChunks + 1> heights);

/// −100‖(s₀, s₁)‖ − 100‖(s₂, s₃)‖ − 100|s₄| + 10 s₆ + 10 s₇.
double shaping(const StateVector& s);

/// An impulse on the lander: its vector (N·s) and where it acts (world point, m).
struct EngineImpulse {
  double ix = 0.0, iy = 0.0;
  double px = 0.0, py = 0.0;
};

/// The main engine's impulse at throttle `power` (1 discrete, 0.5…1 continuous) for a lander at
/// (x, y) with angle `angle` and this step's two dispersion draws.
EngineImpulse mainEngineImpulse(double x, double y, double angle, const std::array<double, 2>& dispersion,
                                double power);

/// A side engine's impulse; `direction` is −1 (discrete 1) or +1 (discrete 3), `power` 1 discrete
/// or 0.5…1 continuous. Applied 17 px sideways and 14 px up, as Gymnasium does (its documented
/// mismatch with SIDE_ENGINE_HEIGHT).
EngineImpulse sideEngineImpulse(double x, double y, double angle, const std::array<double, 2>& dispersion,
                                double direction, double power);

/// tanh(sin(0.02 k) + sin(0.01 π k)): the wind's and the turbulence's shape at index k.
double windShape(double k);

/// The two throttles of an action: main power m (0, or 1 discrete, or (clip(a₀, 0, 1) + 1)/2) and
/// side power s with its direction (0 when the side engine is off).
struct Throttle {
  double main = 0.0;
  double side = 0.0;
  double sideDirection = 0.0;
};

/// Discrete action 0 (noop), 1 (left engine: direction −1), 2 (main), 3 (right engine: +1).
Throttle discreteThrottle(int action);
/// Continuous (a₀, a₁), clipped to [−1, 1]: main on for a₀ > 0, side on for |a₁| > 0.5.
Throttle continuousThrottle(double a0, double a1);

}  // namespace dojo::scenes::lunar
