#pragma once
// Small run directories written by the tests themselves (no simulator involved): a world built
// in code and the CSV files of engine/record/run_schema.h.

#include <filesystem>
#include <string>

#include "engine/world/world.h"

namespace auvsim::testing {

// A fresh, empty directory under the build tree, named after the running test.
std::filesystem::path FreshTestDir(const std::string& suffix = "");

// World: ellipsoid + cylinder obstacles, seabed at 12 m, goal, waypoint reference, 96x64 render.
World MakeTestWorld();

// Writes trajectory.csv (straight run along x at 1.5 m/s with a rudder sweep, `duration` s at
// `rate` rows/s), plan.csv, constraints.csv and obstacles.csv (the cylinder moves along y).
void WriteTestRun(const std::filesystem::path& dir, double duration, double rate);

void WriteFile(const std::filesystem::path& file, const std::string& text);

}  // namespace auvsim::testing
