// A downstream program: includes the umbrella header and checks one forward kinematics result.
#include <cstdio>

#include <lego/lego.hpp>

int main() {
  using namespace lego::kinematics;
  Joint j;
  j.name = "hinge";
  j.axis = Eigen::Vector3d::UnitZ();
  const Model model({j}, {{"tip", 0, lego::SE3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 0, 0))}});
  Data data(model);
  fk(model, data, Eigen::VectorXd::Constant(1, lego::ScalarTraits<double>::pi() / 2));
  const double err = (data.frame_pose[0].p - Eigen::Vector3d(0, 1, 0)).norm();
  std::printf("lego consumer: tip error %.3g\n", err);
  return err < 1e-12 ? 0 : 1;
}
