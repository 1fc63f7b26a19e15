#include "core/refine/error_function.h"

#include <catch2/catch.hpp>

#include "core/refine/oracle_error.h"
#include "core/refine/refiner.h"
#include "tests/refine/refine_fixtures.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

class CountingBackend;

// J(theta) = scale * |t| + offset (t in mm), evaluated through a CountingBackend.
class LinearError : public ErrorFunction {
 public:
  LinearError(double scale, double offset, CountingBackend* backend)
      : scale_(scale), offset_(offset), backend_(backend) {}
  std::vector<double> Evaluate(const std::vector<Rigid3d>& poses) override {
    std::vector<double> v;
    for (const Rigid3d& p : poses) v.push_back(scale_ * p.translation.norm() + offset_);
    return v;
  }
  ErrorBackend* backend() override;

 private:
  double scale_, offset_;
  CountingBackend* backend_;
};

// Counts its EvaluateMany calls and the functions of each.
class CountingBackend : public ErrorBackend {
 public:
  std::vector<std::vector<double>> EvaluateMany(const std::vector<ErrorFunction*>& functions,
                                                const std::vector<std::vector<Rigid3d>>& poses) override {
    calls.push_back(functions.size());
    std::vector<std::vector<double>> out;
    for (size_t i = 0; i < functions.size(); ++i) out.push_back(functions[i]->Evaluate(poses[i]));
    return out;
  }
  std::vector<size_t> calls;
};

ErrorBackend* LinearError::backend() { return backend_; }

Rigid3d At(double x, double y, double z) { return Rigid3d{Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, y, z)}; }

std::unique_ptr<EnsembleErrorFunction> Pair(
    double s0, double o0, CountingBackend* b0, double s1, double o1, CountingBackend* b1) {
  std::vector<std::unique_ptr<ErrorFunction>> m;
  m.push_back(std::make_unique<LinearError>(s0, o0, b0));
  m.push_back(std::make_unique<LinearError>(s1, o1, b1));
  return std::make_unique<EnsembleErrorFunction>(std::move(m));
}

TEST_CASE("EnsembleErrorFunction.MeanOfItsMembers", "[refine]") {
  CountingBackend a, b;
  auto e = Pair(1.0, 0.0, &a, 3.0, 2.0, &b);
  // |t| = 5 and 10: (5 + 17) / 2 = 11, (10 + 32) / 2 = 21.
  const std::vector<double> v = e->Evaluate({At(3, 4, 0), At(0, 6, 8)});
  REQUIRE(v.size() == 2);
  CHECK(v[0] == Approx(11.0));
  CHECK(v[1] == Approx(21.0));
  CHECK(a.calls == std::vector<size_t>{1});
  CHECK(b.calls == std::vector<size_t>{1});
}

TEST_CASE("EnsembleErrorFunction.MembersSharingABackendAreBatched", "[refine]") {
  // Three instances, each the mean of "its object's critic" (backend a) and "the generic one" (b):
  // one EvaluateMany of a and one of b for all three, not three each.
  CountingBackend a, b;
  std::vector<std::unique_ptr<EnsembleErrorFunction>> es;
  for (int i = 0; i < 3; ++i) es.push_back(Pair(1.0, i, &a, 1.0, -i, &b));
  CountingBackend plain;
  LinearError alone(2.0, 0.0, &plain);  // not an ensemble: its own group
  std::vector<ErrorFunction*> fs = {es[0].get(), &alone, es[1].get(), es[2].get()};
  const std::vector<std::vector<double>> v =
      EvaluateJointly(fs, {{At(0, 0, 1)}, {At(0, 0, 1)}, {At(0, 0, 2), At(0, 0, 3)}, {At(0, 0, 4)}});
  CHECK(a.calls == std::vector<size_t>{3});
  CHECK(b.calls == std::vector<size_t>{3});
  CHECK(plain.calls == std::vector<size_t>{1});
  CHECK(v[0] == std::vector<double>{1.0});  // (1 + 0 + 1 - 0) / 2
  CHECK(v[1] == std::vector<double>{2.0});
  CHECK(v[2] == std::vector<double>{2.0, 3.0});  // offsets +1 and -1 cancel
  CHECK(v[3] == std::vector<double>{4.0});
}

TEST_CASE("EnsembleErrorFunction.RejectsMismatchedEnsembles", "[refine]") {
  CountingBackend a;
  CHECK_THROWS(EnsembleErrorFunction({}));
  std::vector<std::unique_ptr<ErrorFunction>> one;
  one.push_back(std::make_unique<LinearError>(1.0, 0.0, &a));
  EnsembleErrorFunction single(std::move(one));
  auto pair = Pair(1.0, 0.0, &a, 1.0, 0.0, &a);
  CHECK_THROWS(EvaluateJointly({&single, pair.get()}, {{At(0, 0, 1)}, {At(0, 0, 1)}}));
}

TEST_CASE("EnsembleErrorFunction.OfTheOracleWithItselfRefinesAsTheOracle", "[refine]") {
  // (x + x) / 2 == x exactly, so the refiner must take the very same steps.
  Rng rng = testing::SeededRng("EnsembleErrorFunction.OfTheOracleWithItselfRefinesAsTheOracle");
  const Eigen::Matrix3Xd points = testing::MakeObjectPoints(rng, 200);
  const double diameter = testing::Diameter(points);
  const Rigid3d gt = testing::RandomGtPose(rng);
  const Rigid3d proposal = testing::PerturbPose(rng, gt, diameter, 8.0, 0.03, 0.06);
  RefineOptions options;
  options.iterations = 20;
  OracleErrorFunction oracle(testing::kLmCam, points, diameter, gt);
  std::vector<std::unique_ptr<ErrorFunction>> m;
  m.push_back(std::make_unique<OracleErrorFunction>(testing::kLmCam, points, diameter, gt));
  m.push_back(std::make_unique<OracleErrorFunction>(testing::kLmCam, points, diameter, gt));
  EnsembleErrorFunction twice(std::move(m));
  const ObjectModel object{diameter, {}};
  const RefineResult a =
      RefinePose(proposal, testing::kLmCam, testing::kWidth, testing::kHeight, object, oracle, options);
  const RefineResult b =
      RefinePose(proposal, testing::kLmCam, testing::kWidth, testing::kHeight, object, twice, options);
  REQUIRE(a.stats.status == RefineStatus::kOk);
  REQUIRE(b.stats.status == RefineStatus::kOk);
  CHECK(a.stats.errors == b.stats.errors);
  CHECK(a.cam_from_model.translation == b.cam_from_model.translation);
  CHECK(a.cam_from_model.rotation == b.cam_from_model.rotation);
  CHECK(b.stats.final_error < a.stats.initial_error);
}

}  // namespace
}  // namespace ppc
