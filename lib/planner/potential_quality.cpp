#include "lib/planner/potential_quality.hpp"

namespace eigenhand::planner {

quality::GwsQuality potential_quality(const std::vector<PotentialContact>& contacts, const Eigen::Vector3d& origin,
                                      const PotentialQualitySettings& s) {
  Eigen::MatrixXd all(6, 0);
  for (const PotentialContact& c : contacts) {
    const double weight = 1.0 - c.delta;
    if (!(weight > 0.0)) continue;  // too far (or NaN): no part in the GWS
    quality::GwsContact g;
    g.point = c.point;
    g.normal = c.normal;
    g.friction = s.friction;
    g.model = model::ContactModel::pcwf;
    const Eigen::MatrixXd w = quality::gws_wrenches({g}, origin, s.friction_edges, s.rho);
    all.conservativeResize(6, all.cols() + w.cols());
    all.rightCols(w.cols()) = weight * w;
  }
  if (all.cols() == 0) {
    quality::GwsQuality q;
    q.status = quality::GwsStatus::degenerate;
    q.message = "no desired contact within reach of the object (every 1 - Delta_i <= 0)";
    return q;
  }
  return quality::gws_quality(all, /*volume=*/false);
}

}  // namespace eigenhand::planner
