// The route planner's exact nearest neighbours and its state space: the Dubins lower bound never
// exceeds OMPL's distance (random pairs and the degenerate ones OMPL's tolerances act on), the
// neighbours are a linear scan's, and the memoised distance is OMPL's bit for bit.

#include "control/planning/dubins_nearest_neighbors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "control/planning/dubins_depth_space.h"

namespace auvsim {
namespace {

namespace ob = ompl::base;

struct Node {
  ob::State* state;
};

// OMPL's own compound space (no memo) and ours, on the same subspaces.
struct Spaces {
  explicit Spaces(double radius) : radius(radius) {
    auto dubins = std::make_shared<ob::DubinsStateSpace>(radius);
    ob::RealVectorBounds xy(2);
    xy.setLow(-200);
    xy.setHigh(200);
    dubins->setBounds(xy);
    auto depth = std::make_shared<ob::RealVectorStateSpace>(1);
    depth->setBounds(-50, 50);
    plain = std::make_shared<ob::CompoundStateSpace>();
    plain->addSubspace(dubins, 1.0);
    plain->addSubspace(depth, 1.0);
    plain->lock();
    memo = std::make_shared<DubinsDepthSpace>(dubins, depth);
  }
  double radius;
  std::shared_ptr<ob::CompoundStateSpace> plain;
  std::shared_ptr<DubinsDepthSpace> memo;
};

void Set(ob::State* state, double x, double y, double yaw, double z) {
  auto* compound = state->as<ob::CompoundState>();
  auto* se2 = compound->as<ob::SE2StateSpace::StateType>(0);
  se2->setXY(x, y);
  se2->setYaw(yaw);
  compound->as<ob::RealVectorStateSpace::StateType>(1)->values[0] = z;
}

struct Values {
  double x, y, yaw, z;
};
Values Get(const ob::State* state) {
  const auto* compound = state->as<ob::CompoundState>();
  const auto* se2 = compound->as<ob::SE2StateSpace::StateType>(0);
  return {se2->getX(), se2->getY(), se2->getYaw(),
          compound->as<ob::RealVectorStateSpace::StateType>(1)->values[0]};
}

double Bound(const Spaces& spaces, const ob::State* from, const ob::State* to, bool direction) {
  const Values a = Get(from), b = Get(to);
  return DubinsDistanceLowerBound(b.x - a.x, b.y - a.y, b.z - a.z, a.yaw, b.yaw, spaces.radius,
                                  direction);
}

// Pairs of every kind: random at several scales, and the near-degenerate ones where OMPL's
// Dubins code clamps and snaps (coincident positions, straight lines, pure arcs, circles two
// radii apart, headings a hair from each other).
class PairSource {
 public:
  PairSource(double radius, unsigned seed) : radius_(radius), rng_(seed) {}
  void Next(ob::State* from, ob::State* to) {
    const double yaw0 = Uniform(-M_PI, M_PI);
    const double x0 = Uniform(-50, 50), y0 = Uniform(-50, 50), z0 = Uniform(-5, 5);
    const double tiny = std::pow(10.0, Uniform(-12, -3));
    double x1, y1, yaw1, z1 = Chance(0.5) ? z0 : z0 + Uniform(-3, 3);
    switch (std::uniform_int_distribution<int>(0, 6)(rng_)) {
      case 0: {  // anywhere within a scale from 0.01 to 30 radii
        const double scale = radius_ * std::pow(10.0, Uniform(-2, 1.5));
        x1 = x0 + scale * Uniform(-1, 1);
        y1 = y0 + scale * Uniform(-1, 1);
        yaw1 = Uniform(-M_PI, M_PI);
        break;
      }
      case 1:  // (almost) the same position
        x1 = x0 + tiny * Uniform(-1, 1);
        y1 = y0 + tiny * Uniform(-1, 1);
        yaw1 = Chance(0.5) ? yaw0 + tiny * Uniform(-1, 1) : Uniform(-M_PI, M_PI);
        break;
      case 2: {  // straight ahead (or behind), heading (almost) kept
        const double length = radius_ * Uniform(-10, 10);
        x1 = x0 + length * std::cos(yaw0);
        y1 = y0 + length * std::sin(yaw0);
        yaw1 = yaw0 + (Chance(0.5) ? 0.0 : tiny * Uniform(-1, 1));
        break;
      }
      case 3: {  // on a turning circle, tangent: a pure arc
        const double side = Chance(0.5) ? 1.0 : -1.0, turn = Uniform(0, 2 * M_PI);
        x1 = x0 + side * radius_ * (std::sin(yaw0 + side * turn) - std::sin(yaw0));
        y1 = y0 - side * radius_ * (std::cos(yaw0 + side * turn) - std::cos(yaw0));
        yaw1 = yaw0 + side * turn + (Chance(0.5) ? 0.0 : tiny * Uniform(-1, 1));
        break;
      }
      case 4: {  // turning circles two radii apart (OMPL's RSL/LSR with no straight part)
        const double side = Chance(0.5) ? 1.0 : -1.0;
        const double cx = x0 - side * radius_ * std::sin(yaw0);
        const double cy = y0 + side * radius_ * std::cos(yaw0);
        const double at = Uniform(-M_PI, M_PI), gap = 2 * radius_ * (1 + tiny * Uniform(-1, 1));
        const double ox = cx + gap * std::cos(at), oy = cy + gap * std::sin(at);
        const double on = Uniform(-M_PI, M_PI);
        x1 = ox + radius_ * std::cos(on);
        y1 = oy + radius_ * std::sin(on);
        yaw1 = on + side * M_PI / 2;
        break;
      }
      case 5:  // heading reversed, close by
        x1 = x0 + radius_ * Uniform(-0.5, 0.5);
        y1 = y0 + radius_ * Uniform(-0.5, 0.5);
        yaw1 = yaw0 + M_PI + tiny * Uniform(-1, 1);
        break;
      default:  // far apart
        x1 = Uniform(-150, 150);
        y1 = Uniform(-150, 150);
        yaw1 = Uniform(-M_PI, M_PI);
        break;
    }
    Set(from, x0, y0, yaw0, z0);
    Set(to, x1, y1, std::remainder(yaw1, 2 * M_PI), z1);
  }

 private:
  double Uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  bool Chance(double p) { return std::bernoulli_distribution(p)(rng_); }
  double radius_;
  std::mt19937_64 rng_;
};

TEST(DubinsDistanceLowerBound, NeverExceedsOmplsDistance) {
  for (const double radius : {3.7, 1.0, 12.0}) {
    const Spaces spaces(radius);
    ob::State* from = spaces.plain->allocState();
    ob::State* to = spaces.plain->allocState();
    PairSource pairs(radius, 11);
    int sharper = 0;
    constexpr int kPairs = 200000;
    for (int i = 0; i < kPairs; ++i) {
      pairs.Next(from, to);
      const double distance = spaces.plain->distance(from, to);
      const double cheap = Bound(spaces, from, to, false);
      const double sharp = Bound(spaces, from, to, true);
      ASSERT_LE(cheap, distance) << "radius " << radius << " pair " << i;
      ASSERT_LE(sharp, distance) << "radius " << radius << " pair " << i;
      const Values a = Get(from), b = Get(to);
      const double straight = std::hypot(b.x - a.x, b.y - a.y) + std::abs(b.z - a.z);
      sharper += sharp > 1.5 * straight + 0.1 * radius;
    }
    // The heading terms are what the bound adds to the straight line: often much more.
    EXPECT_GT(sharper, kPairs / 10) << "radius " << radius;
    spaces.plain->freeState(from);
    spaces.plain->freeState(to);
  }
}

TEST(DubinsDepthSpace, DistanceIsOmplsBitForBitAsStatesAreReused) {
  const Spaces spaces(3.7);
  std::vector<ob::State*> states;
  for (int i = 0; i < 64; ++i) states.push_back(spaces.plain->allocState());
  PairSource pairs(3.7, 5);
  std::mt19937 rng(3);
  std::uniform_int_distribution<size_t> pick(0, states.size() - 1);
  for (size_t i = 0; i + 1 < states.size(); i += 2) pairs.Next(states[i], states[i + 1]);
  int repeated = 0;
  for (int i = 0; i < 100000; ++i) {
    // Rewrite a state now and then: a memo keyed by where states live would go stale.
    if (i % 7 == 0) {
      const size_t k = pick(rng) & ~size_t{1};
      pairs.Next(states[k], states[k + 1]);
    }
    const ob::State* a = states[pick(rng)];
    const ob::State* b = states[pick(rng)];
    const double expected = spaces.plain->distance(a, b);
    const double memo = spaces.memo->distance(a, b);
    ASSERT_EQ(std::memcmp(&expected, &memo, sizeof(double)), 0) << expected << " vs " << memo;
    const double again = spaces.memo->distance(a, b);
    ASSERT_EQ(std::memcmp(&expected, &again, sizeof(double)), 0);
    repeated += a == b;
  }
  EXPECT_GT(repeated, 0);
  for (ob::State* s : states) spaces.plain->freeState(s);
}

TEST(DubinsNearestNeighbors, NeighboursAreTheLinearScans) {
  const Spaces spaces(3.7);
  std::mt19937 rng(9);
  // The planning worlds' scale. (Debian's OMPL 1.5 keeps its asserts, and one in dubinsRSL
  // aborts on rare pairs whose first turn mod2pi snaps from nearly 2 pi to 0 ahead of a long
  // straight part: this seed met one 64 m apart in a 60 x 40 m region.)
  std::uniform_real_distribution<double> x(0, 40), y(-12, 12), z(4, 8), yaw(-M_PI, M_PI);
  std::vector<Node> nodes(1500);
  for (Node& n : nodes) {
    n.state = spaces.plain->allocState();
    // Clustered in part, so ties and near-ties at one position and heading occur.
    const bool cluster = std::bernoulli_distribution(0.2)(rng);
    Set(n.state, cluster ? 20 + 0.01 * x(rng) : x(rng), cluster ? 0.0 : y(rng),
        cluster ? 0.5 : yaw(rng), z(rng));
  }
  long measured = 0;
  DubinsNearestNeighbors<Node*> nn(3.7);
  nn.setDistanceFunction([&](Node* const& a, Node* const& b) {
    ++measured;
    return spaces.plain->distance(a->state, b->state);
  });
  Node query{spaces.plain->allocState()};
  std::vector<Node*> got;
  long queries = 0, scanned = 0;
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (i % 25 == 24) {
      Set(query.state, x(rng), y(rng), yaw(rng), z(rng));
      // The linear scan: every element, sorted by (distance, insertion order).
      std::vector<std::pair<double, size_t>> all;
      for (size_t j = 0; j < i; ++j)
        all.emplace_back(spaces.plain->distance(nodes[j].state, query.state), j);
      std::sort(all.begin(), all.end());
      for (const size_t k : {size_t{1}, size_t{7}, size_t{30}}) {
        measured = 0;
        nn.nearestK(&query, k, got);
        ASSERT_EQ(got.size(), std::min(k, i));
        for (size_t j = 0; j < got.size(); ++j) ASSERT_EQ(got[j], &nodes[all[j].second]);
        ++queries;
        scanned += measured;
      }
      const double radius = 8.0;
      nn.nearestR(&query, radius, got);
      size_t within = 0;
      while (within < all.size() && all[within].first <= radius) ++within;
      ASSERT_EQ(got.size(), within);
      for (size_t j = 0; j < got.size(); ++j) ASSERT_EQ(got[j], &nodes[all[j].second]);
    }
    nn.add(&nodes[i]);
  }
  // The bound prunes: far fewer distances than a scan of all elements (on average 750 here).
  EXPECT_LT(scanned, queries * 750 / 4);
  spaces.plain->freeState(query.state);
  for (Node& n : nodes) spaces.plain->freeState(n.state);
}

}  // namespace
}  // namespace auvsim
