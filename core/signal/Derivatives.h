// Velocity and acceleration of (filtered) positions, per valid run, in mm/s and
// mm/s^2: the inputs of the velocity and acceleration criteria.
#pragma once

#include "io/Take.h"

#include <Eigen/Core>

namespace md::signal {

struct Kinematics {
  Positions velocity;       // frames x (3 * markers), mm/s; NaN where invalid
  Positions acceleration;   // frames x (3 * markers), mm/s^2; NaN where invalid
  Validity velocity_valid;  // frames x markers
  Validity acceleration_valid;
};

// Within each valid run (never across a gap), with dt = 1 / rate:
//  velocity: central difference (p[i+1] - p[i-1]) / (2 dt) inside the run; one-sided first
//    differences (p[1] - p[0]) / dt and (p[n-1] - p[n-2]) / dt at its ends, as numpy.gradient.
//    Runs of one sample have no velocity (invalid).
//  acceleration: second difference (p[i+1] - 2 p[i] + p[i-1]) / dt^2 inside the run; at the
//    ends the neighbouring interior value is copied, which is the one-sided 3-point second
//    difference (p[2] - 2 p[1] + p[0]) / dt^2. Runs shorter than 3 samples have none.
// Both are exact for quadratics except the end velocities (error a * dt / 2 for p = a t^2/2).
Kinematics differentiate(const Positions& positions, const Validity& valid, double rate_hz);
Kinematics differentiate(const Take& take);

// Per-marker norms of a frames x (3 * markers) block: speed from velocity, etc.
using MarkerScalars = Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
MarkerScalars magnitudes(const Positions& vectors);

}  // namespace md::signal
