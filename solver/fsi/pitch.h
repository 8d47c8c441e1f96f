#pragma once
// Passive pitch about the pivot: I theta'' + c theta' + K theta = C_M (paper eq. eqn_pitch),
// optionally with a hard angle limiter |theta| <= theta_max (Raut et al. 2025).
// Integrated by the Newmark average-acceleration rule (trapezoidal, second order,
// unconditionally stable for the spring):
//   theta1 = theta0 + dt omega0 + dt^2/4 (alpha0 + alpha1),  omega1 = omega0 + dt/2 (alpha0 +
//   alpha1)
// with alpha1 = (C_M1 - c omega1 - K theta1) / I solved in closed form for a given C_M1.
namespace wap {

struct PitchParams {
  double I = 0.28;        // moment of inertia (non-dimensional, 2 I* / (rho C^4 b))
  double K = 0.0;         // spring stiffness (2 K* / (rho U^2 C^2 b))
  double damping = 0.0;   // linear damping c
  double theta_max = 0.0; // limiter; 0 = none
  // Readings of the paper's model for testing it (issue 14); the defaults are the model as its
  // equation writes it. The hydrodynamic moment drives the pitch times moment_scale (0.5: C_M
  // read without the factor 2 of its definition), and a mass centre x_cg behind the pivot
  // (static_moment S = 2 m x_cg / (rho C^3 b)) adds the heave's inertial moment -S h'' cos(theta).
  double moment_scale = 1.0;
  double static_moment = 0.0;
};

struct PitchState {
  double theta = 0.0, omega = 0.0, alpha = 0.0;
};

// The moment that drives the pitch for a hydrodynamic C_M, the heave acceleration h'' and the
// angle: moment_scale C_M - static_moment h'' cos(theta).
double driving_moment(const PitchParams& p, double C_M, double hddot, double theta);
// The angle at the end of a step of dt before its acceleration is known (Newmark's predictor,
// theta + dt omega + dt^2/4 alpha): where the static moment's cos(theta) is taken.
double predicted_angle(const PitchState& s, double dt);

// The state after one step of dt under the moment C_M1 acting at the end of the step.
PitchState pitch_step(const PitchParams& p, const PitchState& s, double dt, double C_M1);

} // namespace wap
