#pragma once
// Deterministic k-means (k-means++ seeding with a seeded generator, then Lloyd iterations),
// used to place FITC inducing points where the training inputs are.

#include <Eigen/Core>

namespace auvsim {

// Returns min(k, number of distinct rows) centres (one per row) of the rows of `points`.
// Empty clusters are re-seeded at the point farthest from its centre. Throws GpError when
// `points` is empty or non-finite or k < 1.
Eigen::MatrixXd KMeansCentres(const Eigen::MatrixXd& points, int k, unsigned seed,
                              int max_iterations = 100);

}  // namespace auvsim
