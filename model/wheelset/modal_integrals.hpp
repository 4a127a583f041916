#pragma once
/// Modal integrals of the flexible wheelset that depend on its basis only (not on the speed or
/// the loads): the gyroscopic G, the convective A, the centrifugal load f per Ω² and the gravity
/// sums (flexible_wheelset.hpp's equation of motion; docs/wheelset.md). Computed once per basis
/// and stored with it in the modal cache (io/wheelset_factory.cpp): they were 0.38e9 of the
/// 2.2e9 instructions of a cached full-model set-up.
#include <Eigen/Core>

#include "model/wheelset/modal_basis.hpp"

namespace wtsim::wheelset {

/// Bump when the construction of modal_integrals() changes: cache entries of an older
/// construction are then rebuilt (the version is part of their key).
inline constexpr int kModalIntegralsVersion = 1;

/// The basis' shapes node-major: column = node, rows (R, T, Y) of every shape column
/// (contiguous reads when interpolating at a point): 3 · shape count × node count.
Eigen::MatrixXd node_major_shapes(const WheelsetModalBasis& b);

/// G, A, f and the gravity sums of `b` by quadrature over its mesh; node_major = node_major_shapes(b).
WheelsetModalIntegrals modal_integrals(const WheelsetModalBasis& b, const Eigen::MatrixXd& node_major);

}  // namespace wtsim::wheelset
