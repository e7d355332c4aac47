// Reads a per-grasp QP recorded as text (tests/solvers/data): lines starting
// with '#' are comments; then m n p, A (m rows of n), f (m), E (p rows of n), b (p),
// and, in the recorded contact events, the start the closing gave the QP (n),
// read into `start` when asked for (left empty when the file has none).
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "solvers/qp_types.hpp"

namespace eigenhand::test {

inline solvers::LsqProblem read_recorded_qp(const std::string& path, Eigen::VectorXd* start = nullptr) {
  std::ifstream in(path);
  std::stringstream body;
  for (std::string line; std::getline(in, line);)
    if (line.empty() || line[0] != '#') body << line << '\n';
  int m = 0, n = 0, p = 0;
  body >> m >> n >> p;
  solvers::LsqProblem pr;
  pr.A.resize(m, n);
  pr.f.resize(m);
  pr.E.resize(p, n);
  pr.b.resize(p);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) body >> pr.A(i, j);
  for (int i = 0; i < m; ++i) body >> pr.f[i];
  for (int i = 0; i < p; ++i)
    for (int j = 0; j < n; ++j) body >> pr.E(i, j);
  for (int i = 0; i < p; ++i) body >> pr.b[i];
  EXPECT_FALSE(body.fail()) << path;
  if (start) {
    Eigen::VectorXd x(n);
    for (int j = 0; j < n && body >> x[j]; ++j) {
    }
    *start = body.fail() ? Eigen::VectorXd() : x;
  }
  return pr;
}

}  // namespace eigenhand::test
