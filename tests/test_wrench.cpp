// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "finite_difference.h"
#include "mcdpr/wrench/differentiable.h"
#include "mcdpr/wrench/workspace_map.h"
#include "mcdpr/wrench/wrench_model.h"
#include "qhull_facets.h"
#include "test_robots.h"

namespace mcdpr {
namespace {

using testing::RandomState;
using testing::RingRobot;
using testing::StateOf;

WrenchModel ModelOf(const Robot& r, const Eigen::Vector3d& disturbance = Eigen::Vector3d::Zero()) {
  return WrenchModel(r, MakeRequiredWrenchSet(r.platform_mass, r.gravity, disturbance));
}

// Independent mu: convex hull (qhull) of the 2^m images W t of the tension-box corners, then the
// smallest signed distance of the RWS box corners to its facets.
double QhullCapacityMargin(const PoseEvaluation& e, const RequiredWrenchSet& rws) {
  const int m = static_cast<int>(e.cables.size());
  std::vector<double> points;
  for (int mask = 0; mask < (1 << m); ++mask) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int l = 0; l < m; ++l) {
      const TensionInterval& i = e.cables[l].interval;
      f += e.cables[l].direction * ((mask >> l) & 1 ? i.hi : i.lo);
    }
    points.insert(points.end(), {f.x(), f.y(), f.z()});
  }
  double mu = std::numeric_limits<double>::infinity();
  for (const testing::HullFacet& facet : testing::ConvexHullFacets(points)) {
    const Eigen::Vector3d n(facet.normal[0], facet.normal[1], facet.normal[2]);
    for (int corner = 0; corner < 8; ++corner) {
      Eigen::Vector3d v = rws.center;
      for (int a = 0; a < 3; ++a) v[a] += ((corner >> a) & 1 ? 1 : -1) * rws.half_width[a];
      mu = std::min(mu, -(n.dot(v) + facet.offset));
    }
  }
  return mu;
}

class CapacityMarginVsQhull : public ::testing::TestWithParam<int> {};

TEST_P(CapacityMarginVsQhull, AgreesOnRandomConfigurations) {
  const int m = GetParam();
  const Robot robot = RingRobot(m);
  const WrenchModel plain = ModelOf(robot);
  const WrenchModel disturbed = ModelOf(robot, Eigen::Vector3d(0.5, 1.0, 2.0));
  std::mt19937 rng(1234 + m);
  int positive = 0, negative = 0, tipping_limited = 0;
  WrenchWorkspace ws = plain.MakeWorkspace();
  for (int trial = 0; trial < 600; ++trial) {
    const Eigen::VectorXd x = RandomState(m, rng);
    const WrenchModel& model = trial % 2 ? plain : disturbed;
    const PoseEvaluation e = model.Evaluate(x);
    ASSERT_FALSE(e.interval_empty);
    ASSERT_EQ(e.aws.rank, 3);
    const double reference = QhullCapacityMargin(e, model.rws());
    ASSERT_NEAR(e.margin.value, reference, 1e-9) << "trial " << trial;
    ASSERT_NEAR(model.CapacityMarginValue(x, ws), e.margin.value, 1e-12);
    (e.margin.value > 0 ? positive : negative)++;
    for (const CableReport& c : e.cables) tipping_limited += c.interval.limiting_edge_hi >= 0;
    if (e.margin.value >= 0) {
      ASSERT_TRUE(e.tension.feasible) << "trial " << trial;
      Eigen::Matrix3Xd w(3, m);
      for (int j = 0; j < m; ++j) w.col(j) = e.cables[j].direction;
      EXPECT_LT((w * e.tension.tensions - model.rws().center).norm(), 1e-9);
      for (int j = 0; j < m; ++j) {
        EXPECT_GE(e.tension.tensions[j], e.cables[j].interval.lo);
        EXPECT_LE(e.tension.tensions[j], e.cables[j].interval.hi);
      }
    }
  }
  // The sample must exercise both signs of mu and the tipping-limited intervals.
  EXPECT_GT(positive, 50);
  EXPECT_GT(negative, 50);
  EXPECT_GT(tipping_limited, 50);
}

INSTANTIATE_TEST_SUITE_P(Cables, CapacityMarginVsQhull, ::testing::Values(3, 4, 5, 6));

TEST(CapacityMargin, ParallelCablesStillMatchQhull) {
  // Bases 1 and 2 coincide: their cables are parallel and the pair gives no facet.
  const Robot robot = RingRobot(4);
  const WrenchModel model = ModelOf(robot);
  const Eigen::VectorXd x = StateOf({0.1, 0.0, 0.6}, {{1, 0.5}, {1, 0.5}, {-1, 1}, {-0.5, -1}});
  const PoseEvaluation e = model.Evaluate(x);
  EXPECT_NEAR(e.margin.value, QhullCapacityMargin(e, model.rws()), 1e-9);
}

TEST(CapacityMargin, CoplanarCablesGiveFiniteNegativeMargin) {
  // Platform at the exit height: every cable is horizontal, the AWS is flat and cannot lift.
  const Robot robot = RingRobot(4);
  const WrenchModel model = ModelOf(robot);
  const Eigen::VectorXd x = StateOf({0.0, 0.0, 1.2}, {{1, 0}, {0, 1}, {-1, 0}, {0, -1}});
  const PoseEvaluation e = model.Evaluate(x);
  EXPECT_EQ(e.aws.rank, 2);
  EXPECT_TRUE(std::isfinite(e.margin.value));
  EXPECT_NEAR(e.margin.value, -robot.platform_mass * robot.gravity, 1e-9);
  EXPECT_FALSE(e.wrench_feasible());
  for (const Facet& f : e.aws.facets) EXPECT_TRUE(f.normal.allFinite());
}

TEST(CapacityMargin, PlatformOutsideTheBasesHullIsInfeasibleAndFinite) {
  const Robot robot = RingRobot(4);
  const WrenchModel model = ModelOf(robot);
  const Eigen::VectorXd x = StateOf({3.0, 0.2, 0.8}, {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}});
  const PoseEvaluation e = model.Evaluate(x);
  EXPECT_TRUE(std::isfinite(e.margin.value));
  EXPECT_LT(e.margin.value, 0);
  EXPECT_FALSE(e.tension.feasible);
  EXPECT_FALSE(e.wrench_feasible());
  EXPECT_NEAR(e.margin.value, QhullCapacityMargin(e, model.rws()), 1e-9);
}

// The workspace map is mu of the full evaluation at every grid point, with the bases fixed.
TEST(WorkspaceMap, EveryPointIsTheMarginOfThatConfiguration) {
  const WrenchModel model = ModelOf(RingRobot(5));
  Eigen::VectorXd bases = Eigen::VectorXd::Zero(Config::Size(5));
  for (int j = 0; j < 5; ++j) {
    Config::BaseOf(bases, j) =
        1.3 * Eigen::Vector2d(std::cos(2 * M_PI * j / 5 + 0.3), std::sin(2 * M_PI * j / 5 + 0.3));
  }
  const WorkspaceGrid g = MapWorkspace(model, bases, 0.7, {-2, -1.5}, {2, 1.5}, 0.1);
  ASSERT_EQ(g.xs.size(), 41);
  ASSERT_EQ(g.ys.size(), 31);
  EXPECT_DOUBLE_EQ(g.xs[40], 2.0);
  EXPECT_DOUBLE_EQ(g.ys[30], 1.5);
  int feasible = 0, infeasible = 0;
  for (int i = 0; i < g.xs.size(); ++i) {
    for (int k = 0; k < g.ys.size(); ++k) {
      Eigen::VectorXd x = bases;
      x.head<3>() << g.xs[i], g.ys[k], 0.7;
      const double mu = model.Evaluate(x).margin.value;
      ASSERT_NEAR(g.margin(i, k), mu, 1e-12) << g.xs[i] << ", " << g.ys[k];
      (mu >= 0 ? feasible : infeasible) += 1;
    }
  }
  // The map has both sides of the boundary: inside the bases' hull and far outside.
  EXPECT_GT(feasible, 20);
  EXPECT_GT(infeasible, 20);
}

TEST(WorkspaceMap, GridKeepsItsEndsAndRefusesBadSpacing) {
  EXPECT_EQ(GridCoordinates(0, 1, 0.25).size(), 5);
  EXPECT_DOUBLE_EQ(GridCoordinates(0, 1, 0.25)[4], 1.0);
  const Eigen::VectorXd v = GridCoordinates(0, 1, 0.3);
  ASSERT_EQ(v.size(), 4);
  EXPECT_NEAR(v[3], 0.9, 1e-15);
  EXPECT_EQ(GridCoordinates(2, 2, 0.1).size(), 1);
  EXPECT_THROW(GridCoordinates(0, 1, 0), std::invalid_argument);
  EXPECT_THROW(GridCoordinates(0, 1, -0.1), std::invalid_argument);
  EXPECT_THROW(GridCoordinates(1, 0, 0.1), std::invalid_argument);
  EXPECT_THROW(GridCoordinates(0, 1, 1e-9), std::invalid_argument);
  const WrenchModel model = ModelOf(RingRobot(4));
  EXPECT_THROW(MapWorkspace(model, Eigen::VectorXd::Zero(6), 0.7, {-1, -1}, {1, 1}, 0.1),
               std::invalid_argument);
  // 20 001 points per axis are allowed one axis at a time, not 20 001 x 20 001 together.
  EXPECT_THROW(
      MapWorkspace(model, Eigen::VectorXd::Zero(Config::Size(4)), 0.7, {0, 0}, {20, 20}, 0.001),
      std::invalid_argument);
}

TEST(CapacityMargin, LimitingFacetAndVertexAreReported) {
  const Robot robot = RingRobot(4);
  const WrenchModel model = ModelOf(robot, Eigen::Vector3d(1, 1, 1));
  const Eigen::VectorXd x = StateOf({0.2, 0.1, 0.7}, {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}});
  const PoseEvaluation e = model.Evaluate(x);
  ASSERT_GE(e.margin.facet, 0);
  const Facet& f = e.aws.facets[e.margin.facet];
  EXPECT_NEAR(f.offset - f.normal.dot(e.margin.vertex), e.margin.value, 1e-12);
  EXPECT_NEAR((e.margin.vertex - model.rws().center).cwiseAbs().maxCoeff(), 1.0, 1e-12);
}

TEST(Tipping, MomentsMatchHandComputedCase) {
  // Base at the origin, platform at (1, 0, 0.2): u = (-1, 0, 1)/sqrt(2). Edge from (0.15,-0.15)
  // to (0.15,0.15): e = (0,1), d_o = 0.15, b = -0.15/sqrt2 + 1.2/sqrt2 = 0.742462,
  // a = -9 * 9.81 * 0.15 = -13.2435.
  Robot robot = RingRobot(3);
  robot.bases[0].start = {0, 0};
  const TippingModel tip = MakeTippingModel(robot.bases[0], 9.81, TippingHeading::kFixed);
  const Eigen::Vector3d u = Eigen::Vector3d(-1, 0, 1).normalized();
  const ad::V3<double> uv(u.x(), u.y(), u.z());
  EXPECT_NEAR(tip.edges[0].gravity_moment, -13.2435, 1e-12);
  EXPECT_NEAR(TippingCableCoefficient(tip, tip.edges[0], uv, {}), 1.05 / std::sqrt(2.0), 1e-12);
  int edge = -1;
  EXPECT_NEAR(WorstTippingMoment(tip, u, 0.0, 10.0, &edge), -13.2435 + 10.5 / std::sqrt(2.0),
              1e-12);
  EXPECT_EQ(edge, 0);
  const TensionInterval interval = EffectiveTensionInterval(tip, u, 0.0, 0.0, 30.0);
  EXPECT_NEAR(interval.hi, 13.2435 * std::sqrt(2.0) / 1.05, 1e-9);
  EXPECT_EQ(interval.limiting_edge_hi, 0);
}

TEST(Tipping, MomentsMatchEquationFiveOnRandomCases) {
  // Eq. (5) evaluated literally in F0 with cross products, against the split a + b t.
  Robot robot = RingRobot(3);
  BaseSpec& base = robot.bases[0];
  base.cog = {0.03, -0.02, 0.4};
  base.footprint = {{0.2, -0.1}, {0.15, 0.18}, {-0.12, 0.14}, {-0.2, -0.05}, {0.0, -0.2}};
  const TippingModel tip = MakeTippingModel(base, robot.gravity, TippingHeading::kFixed);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-2, 2);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d o(d(rng), d(rng), 0);
    const Eigen::Vector3d p(d(rng), d(rng), 0.5 + 0.25 * d(rng));
    const Eigen::Vector3d a = o + Eigen::Vector3d(0, 0, base.exit_height);
    const Eigen::Vector3d u = (a - p).normalized();
    const double t = 3.0 + d(rng);
    const Eigen::Vector3d g = o + base.cog;
    const Eigen::Vector3d w(0, 0, -base.mass * robot.gravity);
    const int n = static_cast<int>(base.footprint.size());
    for (int e = 0; e < n; ++e) {
      const Eigen::Vector3d c =
          o + Eigen::Vector3d(base.footprint[e].x(), base.footprint[e].y(), 0);
      const Eigen::Vector3d c2 =
          o + Eigen::Vector3d(base.footprint[(e + 1) % n].x(), base.footprint[(e + 1) % n].y(), 0);
      const Eigen::Vector3d edge = (c2 - c).normalized();
      const double eq5 = edge.dot((g - c).cross(w)) + edge.dot((c - p).cross(u)) * t;
      const ad::V3<double> uv(u.x(), u.y(), u.z());
      const double split =
          tip.edges[e].gravity_moment + TippingCableCoefficient(tip, tip.edges[e], uv, {}) * t;
      EXPECT_NEAR(split, eq5, 1e-11);
    }
  }
}

TEST(Tipping, WorstCaseHoldsForEveryHeading) {
  Robot robot = RingRobot(3);
  const BaseSpec& base = robot.bases[0];
  const TippingModel worst = MakeTippingModel(base, robot.gravity, TippingHeading::kWorstCase);
  const Eigen::Vector3d u = Eigen::Vector3d(-0.8, 0.3, 0.4).normalized();
  const double hi = EffectiveTensionInterval(worst, u, 0.7, 0, 100).hi;
  EXPECT_EQ(hi, EffectiveTensionInterval(worst, u, -2.0, 0, 100).hi);  // no heading dependence
  const TippingModel fixed = MakeTippingModel(base, robot.gravity, TippingHeading::kFixed);
  double min_over_headings = 1e9;
  for (int k = 0; k < 3600; ++k) {
    // Turning the base by theta is turning the cable by -theta in the base frame.
    const double th = 2 * M_PI * k / 3600;
    const Eigen::Vector3d ur = Eigen::AngleAxisd(-th, Eigen::Vector3d::UnitZ()) * u;
    const double turned = EffectiveTensionInterval(fixed, u, th, 0, 100).hi;
    EXPECT_NEAR(turned, EffectiveTensionInterval(fixed, ur, 0, 0, 100).hi, 1e-9) << th;
    min_over_headings = std::min(min_over_headings, turned);
  }
  EXPECT_LE(hi, min_over_headings + 1e-9);
  EXPECT_NEAR(hi, min_over_headings, 1e-3);  // attained at some heading (sampled every 0.1 deg)
}

TEST(Tipping, BaseThatTipsWhateverTheTensionIsReported) {
  // Centre of gravity beyond the front edge: the base tips by itself, and a cable pulling it
  // further forward cannot hold it. The interval is empty; mu is finite and negative.
  Robot robot = RingRobot(4);
  robot.bases[0].cog = {0.3, 0.0, 0.35};
  const WrenchModel model = ModelOf(robot);
  const Eigen::VectorXd x = StateOf({0.0, 0.0, 0.7}, {{-1.0, 0.0}, {0, 1}, {1, 0}, {0, -1}});
  const PoseEvaluation e = model.Evaluate(x);
  EXPECT_TRUE(e.interval_empty);
  EXPECT_TRUE(e.cables[0].interval.empty());
  EXPECT_TRUE(std::isfinite(e.margin.value));
  EXPECT_LE(e.margin.value, -(e.cables[0].interval.lo - e.cables[0].interval.hi));
  EXPECT_FALSE(e.wrench_feasible());
  EXPECT_FALSE(e.tension.feasible);
  WrenchWorkspace ws = model.MakeWorkspace();
  EXPECT_EQ(model.CapacityMarginValue(x, ws), e.margin.value);
}

TEST(TensionDistribution, ClosestToMidIntervalAndExact) {
  // With four symmetric cables the balanced solution is unique by symmetry and equal.
  const Robot robot = RingRobot(4);
  const WrenchModel model = ModelOf(robot);
  const Eigen::VectorXd x = StateOf({0, 0, 0.5}, {{1, 0}, {0, 1}, {-1, 0}, {0, -1}});
  const PoseEvaluation e = model.Evaluate(x);
  ASSERT_TRUE(e.tension.feasible);
  const double uz = 0.7 / std::sqrt(1 + 0.49);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(e.tension.tensions[j], 9.81 / (4 * uz), 1e-9);
  }
}

TEST(Derivatives, FacetDistancesAndTippingMomentsMatchFiniteDifferences) {
  for (int m : {4, 6}) {
    const Robot robot = RingRobot(m);
    const WrenchModel model = ModelOf(robot, Eigen::Vector3d(0.3, 0.2, 0.5));
    std::mt19937 rng(99 + m), headings(7 + m);
    int checked = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const Eigen::VectorXd x = RandomState(m, rng, &headings);
      const PoseEvaluation e = model.Evaluate(x);
      for (int fi = 0; fi < static_cast<int>(e.aws.facets.size()); fi += 3) {
        const Facet& f = e.aws.facets[fi];
        const Eigen::Vector3d cross =
            e.cables[f.cable_a].direction.cross(e.cables[f.cable_b].direction);
        const double sign = f.normal.dot(cross) > 0 ? 1.0 : -1.0;
        auto value = [&](const Eigen::VectorXd& v) {
          return FacetSignedDistanceAt(model, v.data(), f.cable_a, f.cable_b, sign,
                                       e.margin.vertex);
        };
        // Same facet, same value as the AWS code.
        ASSERT_NEAR(value(x), f.offset - f.normal.dot(e.margin.vertex), 1e-10);
        Eigen::VectorXd g = Eigen::VectorXd::Zero(x.size());
        if (m == 4) {
          using J = ad::Jet1<Config::Size(4)>;
          std::vector<J> xj;
          for (int i = 0; i < x.size(); ++i) xj.push_back(J::Variable(x[i], i));
          g = FacetSignedDistanceAt(model, xj.data(), f.cable_a, f.cable_b, sign, e.margin.vertex)
                  .g;
        } else {
          using J = ad::Jet1<Config::Size(6)>;
          std::vector<J> xj;
          for (int i = 0; i < x.size(); ++i) xj.push_back(J::Variable(x[i], i));
          g = FacetSignedDistanceAt(model, xj.data(), f.cable_a, f.cable_b, sign, e.margin.vertex)
                  .g;
        }
        // The exact hi_j and max(c, 0) are piecewise smooth: a stencil that straddles a switch
        // of piece has no derivative to compare with, so such samples are left out.
        auto piece = [&](const Eigen::VectorXd& v) {
          const PoseEvaluation ev = model.Evaluate(v);
          const Eigen::Vector3d n =
              sign * ev.cables[f.cable_a].direction.cross(ev.cables[f.cable_b].direction);
          std::vector<int> s;
          for (int l = 0; l < m; ++l) {
            s.push_back(ev.cables[l].interval.limiting_edge_hi);
            // n.u is zero by construction for the facet's own two cables.
            if (l != f.cable_a && l != f.cable_b) s.push_back(n.dot(ev.cables[l].direction) > 0);
          }
          return s;
        };
        bool same_piece = true;
        const double h = std::cbrt(std::numeric_limits<double>::epsilon()) * 4;
        for (int i = 0; i < x.size() && same_piece; ++i) {
          for (double step : {-h, h}) {
            Eigen::VectorXd v = x;
            v[i] += step;
            same_piece = same_piece && piece(v) == piece(x);
          }
        }
        if (!same_piece) continue;
        const Eigen::VectorXd fd = testing::CentralGradient(value, x);
        EXPECT_LT((g - fd).norm(), testing::GradientTolerance(g.norm())) << "m " << m;
        ++checked;
      }
      for (int j = 0; j < m; ++j) {
        for (int o = 0; o < 4; ++o) {
          auto moment = [&](const Eigen::VectorXd& v) {
            return TippingMoment(model, v.data(), j, o, 7.0);
          };
          using J = ad::Jet1<Config::Size(6)>;
          std::vector<J> xj(Config::Size(6));
          for (int i = 0; i < x.size(); ++i) xj[i] = J::Variable(x[i], i);
          const Eigen::VectorXd g = TippingMoment(model, xj.data(), j, o, J(7.0)).g.head(x.size());
          EXPECT_LT((g - testing::CentralGradient(moment, x)).norm(), 1e-6);
        }
      }
    }
    EXPECT_GT(checked, 100);
  }
}

}  // namespace
}  // namespace mcdpr
