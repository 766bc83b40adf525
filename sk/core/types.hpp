// Small linear-algebra vocabulary shared by all modules (Eigen value types). Templated aliases take
// the scalar type so that the same code runs with double and with sk::da::DA.
#pragma once

#include <Eigen/Dense>

namespace sk {

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Vec6 = Eigen::Matrix<T, 6, 1>;
template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

using Vec3d = Eigen::Vector3d;
using Vec6d = Eigen::Matrix<double, 6, 1>;
using Mat3d = Eigen::Matrix3d;
using Mat6d = Eigen::Matrix<double, 6, 6>;
using VecXd = Eigen::VectorXd;
using MatXd = Eigen::MatrixXd;

}  // namespace sk
