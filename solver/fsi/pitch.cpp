#include "pitch.h"

#include <cmath>

namespace wap {

double driving_moment(const PitchParams& p, double C_M, double hddot, double theta) {
  return p.moment_scale * C_M - p.static_moment * hddot * std::cos(theta);
}

double predicted_angle(const PitchState& s, double dt) {
  return s.theta + dt * s.omega + 0.25 * dt * dt * s.alpha;
}

PitchState pitch_step(const PitchParams& p, const PitchState& s, double dt, double C_M1) {
  // Substituting theta1 and omega1 into I alpha1 + c omega1 + K theta1 = C_M1:
  const double theta_pred = s.theta + dt * s.omega + 0.25 * dt * dt * s.alpha;
  const double omega_pred = s.omega + 0.5 * dt * s.alpha;
  const double lhs = p.I + 0.5 * dt * p.damping + 0.25 * dt * dt * p.K;
  PitchState n;
  n.alpha = (C_M1 - p.damping * omega_pred - p.K * theta_pred) / lhs;
  n.theta = theta_pred + 0.25 * dt * dt * n.alpha;
  n.omega = omega_pred + 0.5 * dt * n.alpha;
  if (p.theta_max > 0.0 && std::abs(n.theta) > p.theta_max) {
    // The stop is rigid and inelastic: the foil rests on it until the moment pulls it back.
    n.theta = std::copysign(p.theta_max, n.theta);
    if (n.omega * n.theta > 0.0)
      n.omega = 0.0;
    n.alpha = 0.0;
  }
  return n;
}

} // namespace wap
