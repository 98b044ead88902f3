// `pinocchio_bench MODEL FUNCTION ITERATIONS`: Pinocchio's C++ (header-only, from the pip wheel
// `pin` with Eigen from `cmeel-eigen`) on the model in MODEL, written by tools/pinocchio_bench.py
// from the same reduced URDF model the Pinocchio cross-check uses. Calls FUNCTION (rnea, crba,
// aba, gravity, nle, coriolis, rnea_derivatives, aba_derivatives) ITERATIONS times over a seeded pool of states and prints the
// nanoseconds per call; under `valgrind --tool=callgrind`, two ITERATIONS give instructions per
// call. The model is built in code (no URDF parser), so nothing but headers is needed.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

namespace pin = pinocchio;

static pin::Model load(const char *path) {
  // One line per joint: kind (RX RY RZ R PX PY PZ P RUBX RUBY RUBZ RUB) ax ay az  R(9, row-major) p(3)  mass lever(3) inertia(xx yy zz xy xz yz)
  std::ifstream in(path);
  if (!in) {
    std::cerr << path << ": cannot read the model\n";
    std::exit(2);
  }
  pin::Model model;
  pin::JointIndex parent = 0;
  std::string kind;
  int k = 0;
  while (in >> kind) {
    double ax, ay, az, r[9], p[3], mass, c[3], I[6];
    in >> ax >> ay >> az;
    for (double &x : r) in >> x;
    for (double &x : p) in >> x;
    in >> mass >> c[0] >> c[1] >> c[2];
    for (double &x : I) in >> x;
    Eigen::Matrix3d rot;
    rot << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
    const pin::SE3 placement(rot, Eigen::Vector3d(p[0], p[1], p[2]));
    const Eigen::Vector3d axis(ax, ay, az);
    const std::string name = "joint" + std::to_string(++k);
    pin::JointIndex id;
    if (kind == "RX") id = model.addJoint(parent, pin::JointModelRX(), placement, name);
    else if (kind == "RY") id = model.addJoint(parent, pin::JointModelRY(), placement, name);
    else if (kind == "RZ") id = model.addJoint(parent, pin::JointModelRZ(), placement, name);
    else if (kind == "R") id = model.addJoint(parent, pin::JointModelRevoluteUnaligned(axis), placement, name);
    else if (kind == "PX") id = model.addJoint(parent, pin::JointModelPX(), placement, name);
    else if (kind == "PY") id = model.addJoint(parent, pin::JointModelPY(), placement, name);
    else if (kind == "PZ") id = model.addJoint(parent, pin::JointModelPZ(), placement, name);
    else if (kind == "P") id = model.addJoint(parent, pin::JointModelPrismaticUnaligned(axis), placement, name);
    // continuous joints: q is (cos θ, sin θ)
    else if (kind == "RUBX") id = model.addJoint(parent, pin::JointModelRUBX(), placement, name);
    else if (kind == "RUBY") id = model.addJoint(parent, pin::JointModelRUBY(), placement, name);
    else if (kind == "RUBZ") id = model.addJoint(parent, pin::JointModelRUBZ(), placement, name);
    else if (kind == "RUB") id = model.addJoint(parent, pin::JointModelRevoluteUnboundedUnaligned(axis), placement, name);
    else {
      std::cerr << path << ": joint " << k << ": unknown kind " << kind << "\n";
      std::exit(2);
    }
    Eigen::Matrix3d inertia;
    inertia << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
    model.appendBodyToJoint(id, pin::Inertia(mass, Eigen::Vector3d(c[0], c[1], c[2]), inertia), pin::SE3::Identity());
    parent = id;
  }
  return model;
}

int main(int argc, char **argv) {
  if (argc != 4) {
    std::cerr << "usage: pinocchio_bench MODEL rnea|crba|aba|gravity|nle|coriolis|rnea_derivatives|aba_derivatives "
                 "ITERATIONS\n";
    return 2;
  }
  const pin::Model model = load(argv[1]);
  pin::Data data(model);
  const std::string fn = argv[2];
  const long iters = std::atol(argv[3]);
  const int pool = 64;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::VectorXd> q(pool), v(pool), a(pool);
  for (int i = 0; i < pool; ++i) {
    q[i] = Eigen::VectorXd::NullaryExpr(model.nq, [&] { return 3.0 * u(rng); });
    for (pin::JointIndex j = 1; j < pin::JointIndex(model.njoints); ++j) {
      if (model.joints[j].nq() == 2) {  // a continuous joint: (cos θ, sin θ) of its angle θ
        const int k = model.joints[j].idx_q();
        const double angle = q[i][k];
        q[i][k] = std::cos(angle);
        q[i][k + 1] = std::sin(angle);
      }
    }
    v[i] = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return 3.0 * u(rng); });
    a[i] = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return 10.0 * u(rng); });
  }
  // One loop per algorithm, chosen before timing, so the loop holds nothing but the call.
  double acc = 0.0;
  auto timed = [&](auto call) {
    for (long i = 0; i < iters; ++i) acc += call(int(i % pool));
  };
  const auto t0 = std::chrono::steady_clock::now();
  if (fn == "rnea") timed([&](int k) { return pin::rnea(model, data, q[k], v[k], a[k])[0]; });
  else if (fn == "crba") timed([&](int k) { return pin::crba(model, data, q[k])(0, 0); });
  else if (fn == "aba") timed([&](int k) { return pin::aba(model, data, q[k], v[k], a[k])[0]; });
  else if (fn == "gravity") timed([&](int k) { return pin::computeGeneralizedGravity(model, data, q[k])[0]; });
  else if (fn == "nle") timed([&](int k) { return pin::nonLinearEffects(model, data, q[k], v[k])[0]; });
  else if (fn == "coriolis") timed([&](int k) { return pin::computeCoriolisMatrix(model, data, q[k], v[k])(0, 0); });
  // The derivatives land in `data` (dtau_dq, dtau_dv; ddq_dq, ddq_dv), as their users read them;
  // RNEA's also fill M (∂τ/∂a) and ABA's M⁻¹ (∂q̈/∂τ), which the algorithms make on the way.
  else if (fn == "rnea_derivatives")
    timed([&](int k) {
      pin::computeRNEADerivatives(model, data, q[k], v[k], a[k]);
      return data.dtau_dq(0, 0) + data.dtau_dv(0, 0);
    });
  else if (fn == "aba_derivatives")
    timed([&](int k) {
      pin::computeABADerivatives(model, data, q[k], v[k], a[k]);
      return data.ddq_dq(0, 0) + data.ddq_dv(0, 0);
    });
  else {
    std::cerr << "unknown function " << fn << "\n";
    return 2;
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double ns = std::chrono::duration<double, std::nano>(t1 - t0).count();
  std::printf("%.3f %.17g\n", iters > 0 ? ns / double(iters) : 0.0, acc);
  return 0;
}
