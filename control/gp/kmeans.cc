#include "control/gp/kmeans.h"

#include <algorithm>
#include <limits>
#include <random>
#include <sstream>
#include <vector>

#include "control/gp/gp_error.h"
#include "control/gp/seeded_uniform.h"

namespace auvsim {
namespace {

// Squared distance of every point to its nearest centre among the first `count`, and its index.
void AssignNearest(const Eigen::MatrixXd& points, const Eigen::MatrixXd& centres, int count,
                   Eigen::VectorXd* squared, std::vector<int>* nearest) {
  const Eigen::Index n = points.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    int best_index = 0;
    for (int c = 0; c < count; ++c) {
      const double distance = (points.row(i) - centres.row(c)).squaredNorm();
      if (distance < best) {
        best = distance;
        best_index = c;
      }
    }
    (*squared)(i) = best;
    (*nearest)[i] = best_index;
  }
}

}  // namespace

Eigen::MatrixXd KMeansCentres(const Eigen::MatrixXd& points, int k, unsigned seed,
                              int max_iterations) {
  const Eigen::Index n = points.rows();
  if (n == 0 || k < 1 || !points.allFinite()) {
    std::ostringstream problem;
    problem << "k-means needs finite points and k >= 1 (got " << n << " points, k = " << k << ")";
    throw GpError(problem.str());
  }
  std::mt19937 generator(seed);
  Eigen::MatrixXd centres(std::min<Eigen::Index>(k, n), points.cols());
  Eigen::VectorXd squared(n);
  std::vector<int> nearest(n, 0);

  // k-means++: each new centre drawn with probability proportional to the squared distance.
  centres.row(0) = points.row(SeededIndex(&generator, static_cast<int>(n)));
  int count = 1;
  while (count < centres.rows()) {
    AssignNearest(points, centres, count, &squared, &nearest);
    const double total = squared.sum();
    if (total <= 0.0) break;  // fewer distinct points than k
    double target = SeededUniform(&generator) * total;
    Eigen::Index chosen = n - 1;
    for (Eigen::Index i = 0; i < n; ++i) {
      target -= squared(i);
      if (target <= 0.0 && squared(i) > 0.0) {
        chosen = i;
        break;
      }
    }
    centres.row(count++) = points.row(chosen);
  }
  centres.conservativeResize(count, Eigen::NoChange);

  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    std::vector<int> previous = nearest;
    AssignNearest(points, centres, count, &squared, &nearest);
    if (iteration > 0 && nearest == previous) break;
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(count, points.cols());
    Eigen::VectorXi sizes = Eigen::VectorXi::Zero(count);
    for (Eigen::Index i = 0; i < n; ++i) {
      sums.row(nearest[i]) += points.row(i);
      ++sizes(nearest[i]);
    }
    for (int c = 0; c < count; ++c) {
      if (sizes(c) > 0) {
        centres.row(c) = sums.row(c) / sizes(c);
      } else {
        Eigen::Index farthest = 0;
        squared.maxCoeff(&farthest);
        centres.row(c) = points.row(farthest);
        squared(farthest) = 0.0;
      }
    }
  }
  return centres;
}

}  // namespace auvsim
