#pragma once
// Fits a graspable-part primitive to a mesh when a scene does not annotate
// one (paper 001 §4): an oriented bounding box first (from the principal axes
// of the surface, or the mesh's own axes when that box is smaller), then the
// box, cylinder (about each box axis) or sphere around it whose surface lies
// closest to the mesh's surface.

#include <Eigen/Geometry>

#include <vector>

#include "prehend/engine/shape.h"

namespace prehend {

struct PrimitiveCandidate {
  Primitive primitive;
  Eigen::Isometry3d mesh_from_primitive;
  double error;  ///< RMS distance of the mesh surface to the primitive's surface (m)
};

struct PrimitiveFit {
  PrimitiveCandidate best;
  std::vector<PrimitiveCandidate> candidates;  ///< box, three cylinders, sphere
};

/// Throws InputError for a mesh with no area.
PrimitiveFit fit_primitive(const TriangleMesh& mesh);

}  // namespace prehend
