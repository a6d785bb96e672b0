#pragma once
// Grasp stability from point contacts with Coulomb friction (paper 002 §5):
// force closure, the epsilon quality (Ferrari & Canny: the radius of the
// largest origin-centred ball inside the grasp wrench space) and the volume of
// that space, with GraspIt!'s conventions (docs/conventions.md of the
// project's shared notes) so the numbers compare with the most used grasp
// simulator: an L-edged friction pyramid per contact whose edge forces have a
// unit normal component, torques about the centre of mass divided by the
// object's maximum radius, and the "L1" wrench space = the convex hull of all
// edge wrenches (computed with qhull in 6-D).

#include <Eigen/Core>

#include <vector>

namespace prehend {

struct WrenchContact {
  Eigen::Vector3d position;  ///< world (m)
  Eigen::Vector3d normal;    ///< unit, pointing into the object (the way the finger pushes)
  double mu = 1.0;           ///< Coulomb friction coefficient (paper 002 §5.1: 1)
  int edges = 8;             ///< sides of the friction pyramid
};

struct GraspQuality {
  bool force_closure = false;
  double epsilon = 0.0;  ///< 0 unless force closure
  double volume = 0.0;   ///< 6-D volume of the wrench space hull (0 when it is flat)
  int dimension = 0;     ///< of the wrench space: 6 for a full hull
};

/// The friction pyramid's edge forces of a contact, GraspIt's tangent frame:
/// t1 = normalize(n x X) (n x Z when n is along X), t2 = normalize(n x t1),
/// f_j = n + mu (cos(2 pi j / L) t1 + sin(2 pi j / L) t2).
std::vector<Eigen::Vector3d> friction_edges(const WrenchContact& c);

/// Force closure, epsilon and volume of the L1 grasp wrench space. Torques
/// are (p - centre_of_mass) x f / torque_scale. Degenerate input (no
/// contacts, a flat hull) gives not force-closure and zeros, never an error.
GraspQuality evaluate_grasp(const std::vector<WrenchContact>& contacts, const Eigen::Vector3d& centre_of_mass,
                            double torque_scale);

}  // namespace prehend
