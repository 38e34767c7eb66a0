#pragma once
// The files of a run directory, written by the run loop and read back by `auvsim render` and
// `auvsim plot`. CSV files have one header row; readers look columns up by name.
//
//  trajectory.csv   t,x,y,z,phi,theta,psi,u,v,w,p,q,r, then the applied actuator inputs
//                   (thrust,rudder,stern | tau_x,tau_y,tau_z,tau_k,tau_m,tau_n), then
//                   clearance_m (hull-to-nearest-obstacle signed clearance, inf without
//                   obstacles), then ref_x,ref_y,ref_z when the mission has a reference.
//                   SI units, NED world frame, body-frame velocities.
//  plan.csv         t,stage,x,y,z: the controller's predicted CB positions at each control step
//                   (stage 0 = now). Absent for open loop.
//  constraints.csv  t,obstacle,shape,cx,cy,cz,ax,ay,az: obstacle constraints active at each
//                   control step, inflated as imposed; shape is "ellipsoid" or "cylinder"
//                   (az = half height).
//  obstacles.csv    t,obstacle,cx,cy,cz: obstacle positions, only when some obstacle moves.
//  metrics.json     the run's figures (see engine/run/metrics.h).
//  world.resolved.yaml  the world after every override and default.
//  run.log          what happened, line by line.

#include <string_view>

namespace auvsim::run_files {

inline constexpr std::string_view kTrajectory = "trajectory.csv";
inline constexpr std::string_view kPlan = "plan.csv";
inline constexpr std::string_view kConstraints = "constraints.csv";
inline constexpr std::string_view kObstacles = "obstacles.csv";
inline constexpr std::string_view kMetrics = "metrics.json";
inline constexpr std::string_view kResolvedWorld = "world.resolved.yaml";
inline constexpr std::string_view kLog = "run.log";

}  // namespace auvsim::run_files
