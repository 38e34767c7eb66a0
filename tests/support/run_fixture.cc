#include "tests/support/run_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/record/csv_writer.h"
#include "engine/record/run_schema.h"

namespace auvsim::testing {

std::filesystem::path FreshTestDir(const std::string& suffix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::path(AUVSIM_BINARY_DIR) / "render_test_out" /
      (std::string(info->test_suite_name()) + "." + info->name() + suffix);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

World MakeTestWorld() {
  World world;
  WorldSpec& spec = world.spec;
  spec.name = "render_test";
  spec.environment.seabed_depth = 12.0;
  EllipsoidSpec rock;
  rock.position = Vec3(12, 3, 5);
  rock.radii = Vec3(2, 1.5, 1.5);
  spec.obstacles.push_back(rock);
  CylinderSpec pillar;
  pillar.position = Vec3(20, -3, 6);
  pillar.radii = Eigen::Vector2d(1.0, 1.5);
  pillar.height = 8.0;
  pillar.motion.velocity = Vec3(0, 0.2, 0);
  spec.obstacles.push_back(pillar);
  spec.mission.goal = GoalSpec{Vec3(30, 0, 5), 1.5};
  spec.mission.reference.kind = "waypoints";
  spec.mission.reference.points = {Vec3(0, 0, 5), Vec3(30, 0, 5)};
  spec.mission.reference.speed = 1.5;
  spec.controller.kind = "mpc";
  spec.controller.mpc.model = PredictionModel::kHorizontal;
  spec.controller.mpc.state_min =
      (Eigen::VectorXd(6) << 0, -1, -0.3, -kInf, -kInf, -kInf).finished();
  spec.controller.mpc.state_max = (Eigen::VectorXd(6) << 2, 1, 0.3, kInf, kInf, kInf).finished();
  spec.render.width = 96;
  spec.render.height = 64;
  spec.render.fps = 10;
  spec.render.camera = "chase";
  world.reference = Reference(spec.mission.reference);
  world.meshes.resize(spec.obstacles.size());
  return world;
}

void WriteFile(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << file;
}

void WriteTestRun(const std::filesystem::path& dir, double duration, double rate) {
  std::ostringstream trajectory, plan, constraints, obstacles;
  trajectory << "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,thrust,rudder,stern,clearance_m,ref_x,ref_y,"
                "ref_z\n";
  plan << "t,stage,x,y,z\n";
  constraints << CsvHeader(run_schema::kConstraintColumns);
  obstacles << CsvHeader(run_schema::kObstacleColumns);
  const int rows = static_cast<int>(std::round(duration * rate));
  for (int i = 0; i <= rows; ++i) {
    const double t = i / rate;
    const double x = 1.5 * t, y = 0.5 * std::sin(0.3 * t), psi = 0.15 * std::cos(0.3 * t);
    const double rudder = 0.2 * std::sin(0.5 * t);
    trajectory << t << "," << x << "," << y << ",5,0,0," << psi << ",1.5,0,0,0,0,"
               << -0.045 * std::sin(0.3 * t) << ",3.86," << rudder << ",0," << 10.0 - 0.2 * t << ","
               << 1.5 * t << ",0,5\n";
    for (int stage = 0; stage < 5; ++stage) {
      plan << t << "," << stage << "," << x + 1.5 * stage << "," << y << ",5\n";
    }
    constraints << t << ",0,ellipsoid,12,3,5,2.8,2.3,2.3,1,0,0,0\n";
    constraints << t << ",1,cylinder,20," << -3 + 0.2 * t << ",6,1.8,2.3,4,1,0,0,0\n";
    obstacles << t << ",0,12,3,5\n";
    obstacles << t << ",1,20," << -3 + 0.2 * t << ",6\n";
  }
  WriteFile(dir / "trajectory.csv", trajectory.str());
  WriteFile(dir / "plan.csv", plan.str());
  WriteFile(dir / "constraints.csv", constraints.str());
  WriteFile(dir / "obstacles.csv", obstacles.str());
}

}  // namespace auvsim::testing
