#include "model/system/contact_stiffness_diagonal.hpp"

#include <algorithm>

#include <Eigen/SVD>

namespace wtsim::system {

void add_contact_stiffness_diagonal(WheelRailCoupling& contact, double t, std::vector<double>& y, int wheelset_dofs,
                                    std::vector<double>& diagonal, std::vector<double>& scratch) {
  const std::size_t q0 = contact.settings().wheelset_q_offset, v0 = contact.settings().wheelset_v_offset;
  const Eigen::Index nw = wheelset_dofs;
  // generalized accelerations of this contact alone on the wheelset rows
  const auto accelerations = [&](Eigen::VectorXd& out) {
    contact.evaluate(t, y.data(), nullptr);
    std::fill(scratch.begin(), scratch.end(), 0.0);
    contact.apply_forces(scratch.data());
    out = Eigen::Map<const Eigen::VectorXd>(scratch.data() + v0, nw);
  };
  Eigen::VectorXd base, perturbed;
  accelerations(base);
  // directions: an orthonormal basis of the row space of the functionals the contact read
  Eigen::MatrixXd V;
  const Eigen::MatrixXd B = contact.wheelset_position_functionals();
  if (B.rows() < nw) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B.transpose(), Eigen::ComputeThinU);
    const Eigen::VectorXd& sigma = svd.singularValues();
    Eigen::Index rank = 0;
    while (rank < sigma.size() && sigma[rank] > 1e-12 * sigma[0]) ++rank;
    V = svd.matrixU().leftCols(rank);
  }
  if (V.cols() == 0 || V.cols() >= nw) V = Eigen::MatrixXd::Identity(nw, nw);  // per coordinate
  const double h = 1e-8;  // per unit coordinate direction (the step of the per-coordinate differences before)
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(y.data() + q0, nw);
  for (Eigen::Index k = 0; k < V.cols(); ++k) {
    Eigen::Map<Eigen::VectorXd>(y.data() + q0, nw) = q + h * V.col(k);
    accelerations(perturbed);
    Eigen::Map<Eigen::VectorXd>(y.data() + q0, nw) = q;
    const Eigen::VectorXd Jv = (perturbed - base) / h;
    for (Eigen::Index i = 0; i < nw; ++i) diagonal[std::size_t(i)] -= Jv[i] * V(i, k);
  }
  contact.evaluate(t, y.data(), nullptr);  // the contact's state at y again
}

}  // namespace wtsim::system
