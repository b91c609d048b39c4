#include <limits>

#include "cograsp/quality/quality.h"

namespace cograsp {

Eigen::VectorXd SupportFunction(const WrenchMatrix& wrenches,
                                const Eigen::Matrix<double, 6, Eigen::Dynamic>& directions) {
  if (wrenches.cols() == 0) {
    return Eigen::VectorXd::Constant(directions.cols(), -std::numeric_limits<double>::infinity());
  }
  return (directions.transpose() * wrenches).rowwise().maxCoeff();
}

}  // namespace cograsp
