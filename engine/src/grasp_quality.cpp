#include "prehend/engine/grasp_quality.h"

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacetList.h>

#include <cmath>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace prehend {

std::vector<Eigen::Vector3d> friction_edges(const WrenchContact& c) {
  const Eigen::Vector3d n = c.normal.normalized();
  const Eigen::Vector3d t1 = (std::abs(n.dot(Eigen::Vector3d::UnitX())) > 1.0 - 1e-9 ? n.cross(Eigen::Vector3d::UnitZ())
                                                                                     : n.cross(Eigen::Vector3d::UnitX()))
                                 .normalized();
  const Eigen::Vector3d t2 = n.cross(t1).normalized();
  std::vector<Eigen::Vector3d> out;
  const int edges = std::max(1, c.edges);
  for (int j = 0; j < edges; ++j) {
    const double theta = 2.0 * 3.14159265358979323846 * j / edges;
    out.push_back(n + c.mu * (std::cos(theta) * t1 + std::sin(theta) * t2));
  }
  if (c.mu == 0.0) out.resize(1);  // a frictionless contact pushes along its normal only
  return out;
}

GraspQuality evaluate_grasp(const std::vector<WrenchContact>& contacts, const Eigen::Vector3d& com, double torque_scale) {
  GraspQuality q;
  std::vector<double> points;
  for (const WrenchContact& c : contacts)
    for (const Eigen::Vector3d& f : friction_edges(c)) {
      const Eigen::Vector3d tau = (c.position - com).cross(f) / torque_scale;
      points.insert(points.end(), {f.x(), f.y(), f.z(), tau.x(), tau.y(), tau.z()});
    }
  const int count = static_cast<int>(points.size() / 6);
  if (count < 7) return q;  // fewer than 7 points cannot span 6-D with the origin inside
  // The rank of the wrench set: a flat set has no 6-D hull.
  Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>> w(points.data(), 6, count);
  const Eigen::Matrix<double, 6, 1> mean = w.rowwise().mean();
  q.dimension = static_cast<int>(Eigen::FullPivLU<Eigen::MatrixXd>((w.colwise() - mean)).rank());
  if (q.dimension < 6) return q;
  try {
    orgQhull::Qhull hull;
    hull.runQhull("", 6, count, points.data(), "Qt");
    q.volume = hull.volume();
    double closest = 1e300;
    bool inside = true;
    for (const orgQhull::QhullFacet& f : hull.facetList()) {
      const double offset = f.hyperplane().offset();  // < 0 when the origin is inside
      if (!(offset < -1e-9)) inside = false;
      closest = std::min(closest, -offset);
    }
    q.force_closure = inside;
    q.epsilon = inside ? closest : 0.0;
  } catch (const orgQhull::QhullError&) {
    q = GraspQuality{false, 0.0, 0.0, q.dimension};  // qhull found it flat after all
  }
  return q;
}

}  // namespace prehend
