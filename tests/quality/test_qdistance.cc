#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cograsp/quality/quality.h"
#include "dense_simplex.h"
#include "qdistance_internal.h"
#include "quality_test_util.h"

namespace cograsp {
// This file's own namespace: the suite compiles the quality unit tests as one unity
// build (cmake/CograspHelpers.cmake), where file-local names must not clash.
namespace qdistance_test {
namespace {

using test::ClpDistancePlus;
using test::ClpRho;
using test::CrossPolytope;
using test::RandomGraspWrenches;
using test::RelativeDifference;

TaskLibrary Standard() {
  return LoadTaskLibrary(std::string(COGRASP_SOURCE_DIR) + "/config/tasks.yaml");
}

WrenchFrame Frame(double max_radius) {
  WrenchFrame frame;
  frame.max_radius = max_radius;
  return frame;
}

// 3 x 3 grids of contacts on the four faces x = +-0.1, y = +-0.1 of a box: many coplanar
// wrenches.
std::vector<Contact> BoxGridContacts() {
  std::vector<Contact> grid;
  for (int face = 0; face < 4; ++face) {
    for (double u : {-0.05, 0.0, 0.05}) {
      for (double v : {-0.05, 0.0, 0.05}) {
        Contact c;
        const int axis = face / 2;
        const double side = face % 2 ? -1.0 : 1.0;
        c.position(axis) = 0.1 * side;
        c.position(1 - axis) = u;
        c.position(2) = v;
        c.normal = Eigen::Vector3d::Zero();
        c.normal(axis) = -side;
        grid.push_back(c);
      }
    }
  }
  return grid;
}

TEST(TaskRhoLp, CrossPolytopeClosedForm) {
  // A = {|x|_1 <= a}: t_k = a / |q_k|_1, so rho = a / max_k |q_k|_1:
  // T1..T3 have |e_fy +- e_tau|_1 = 2 -> a/2; T4..T6 have 3 -> a/3.
  const TaskLibrary tasks = Standard();
  for (double a : {0.5, 2.0}) {
    const WrenchMatrix w = CrossPolytope(a);
    for (int t = 0; t < 6; ++t) {
      const double expected = a / (t < 3 ? 2.0 : 3.0);
      EXPECT_NEAR(TaskRhoLp(w, tasks[t]), expected, 1e-12 * a) << tasks[t].name;
      const TaskQuality quality = EvaluateTask(w, tasks[t]);
      EXPECT_NEAR(quality.rho, expected, 1e-12 * a);
      EXPECT_EQ(quality.signed_quality, quality.rho);
      EXPECT_EQ(TaskDistancePlus(w, tasks[t]), 0.0);
    }
  }
}

TEST(TaskDistancePlus, ShiftedCrossPolytopeClosedForm) {
  // A = {|x - c|_1 <= a} with 0 outside, Q = {|x|_1 <= delta} (background only):
  // d+ = L1-distance(0, A) / delta = (|c|_1 - a) / delta.
  const double a = 0.5;
  const double delta = 0.2;
  const Task octahedron = MakeCustomTask("oct", WrenchMatrix(6, 0), delta);
  for (const Eigen::Matrix<double, 6, 1>& c :
       {(Eigen::Matrix<double, 6, 1>() << 3 * a, 0, 0, 0, 0, 0).finished(),
        (Eigen::Matrix<double, 6, 1>() << 0, a, -a, 0, 0, 2 * a).finished()}) {
    WrenchMatrix w = CrossPolytope(a);
    w.colwise() += c;
    const double expected = (c.lpNorm<1>() - a) / delta;
    EXPECT_NEAR(TaskDistancePlus(w, octahedron), expected, 1e-12);
    const TaskQuality quality = EvaluateTask(w, octahedron);
    EXPECT_EQ(quality.rho, 0.0);
    EXPECT_NEAR(quality.signed_quality, -expected, 1e-12);
  }
}

TEST(TaskRhoLp, MatchesClpAndHullOnRandomGrasps) {
  std::mt19937_64 rng(17);
  const TaskLibrary tasks = Standard();
  int closures = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const WrenchMatrix w = RandomGraspWrenches(3 + trial % 6, &rng);
    const HullFacets hull = ComputeHullFacets(w);
    for (const Task& task : tasks) {
      const double lp = TaskRhoLp(w, task);
      const double clp = ClpRho(w, task);
      const double from_hull = TaskRhoFromHull(hull, task);
      EXPECT_LT(RelativeDifference(lp, clp), 1e-9) << trial << task.name << " " << lp << " " << clp;
      EXPECT_LT(RelativeDifference(lp, from_hull), 1e-9) << trial << task.name;
      closures += lp > 0.0;
      if (lp == 0.0) {
        const double d_plus = TaskDistancePlus(w, task);
        EXPECT_LT(RelativeDifference(d_plus, ClpDistancePlus(w, task)), 1e-9) << trial;
        EXPECT_LT(EvaluateTask(w, task).signed_quality, 0.0);
      }
    }
  }
  EXPECT_GT(closures, 24);  // both closure and non-closure sets occur
  EXPECT_LT(closures, 24 * 6);
}

TEST(TaskRhoLp, ManyTasksAtOnceEqualsOneByOne) {
  std::mt19937_64 rng(19);
  const TaskLibrary tasks = Standard();
  for (int trial = 0; trial < 8; ++trial) {
    const WrenchMatrix w = RandomGraspWrenches(4 + trial, &rng);
    const std::vector<double> together = TaskRhoLp(w, tasks);
    ASSERT_EQ(together.size(), tasks.size());
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      EXPECT_LT(RelativeDifference(together[t], TaskRhoLp(w, tasks[t])), 1e-10);
    }
  }
}

TEST(TaskRhoLp, CombinedTorquesAreHarder) {
  // Q(T1) and Q(T2) lie inside Q(T4), etc.: rho(T4) <= min(rho(T1), rho(T2)).
  std::mt19937_64 rng(23);
  const TaskLibrary tasks = Standard();
  int closures = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const WrenchMatrix w = RandomGraspWrenches(6 + trial % 5, &rng);
    std::vector<double> rho;
    for (const Task& task : tasks) rho.push_back(TaskRhoLp(w, task));
    closures += rho[0] > 0.0;
    EXPECT_LE(rho[3], std::min(rho[0], rho[1]) * (1 + 1e-12));
    EXPECT_LE(rho[4], std::min(rho[0], rho[2]) * (1 + 1e-12));
    EXPECT_LE(rho[5], std::min(rho[1], rho[2]) * (1 + 1e-12));
  }
  EXPECT_GE(closures, 10);
}

TEST(TaskRhoLp, MonotoneUnderAddingWrenchesAndScaleFree) {
  std::mt19937_64 rng(29);
  const Task task = Standard()[3];
  WrenchMatrix w = RandomGraspWrenches(4, &rng);
  double previous = TaskRhoLp(w, task);
  for (int step = 0; step < 5; ++step) {
    w = UniteWrenches(w, RandomGraspWrenches(1, &rng));
    const double now = TaskRhoLp(w, task);
    EXPECT_GE(now, previous * (1 - 1e-12));
    previous = now;
  }
  EXPECT_GT(previous, 0.0);
  // The grasp scaled as a whole (positions, centre, R_max) has the same wrenches.
  std::vector<Contact> contacts = test::RandomSphereContacts(6, &rng);
  const double base = TaskRhoLp(PrimitiveWrenches(contacts, Frame(0.1)), task);
  for (Contact& c : contacts) c.position *= 4.0;
  EXPECT_NEAR(TaskRhoLp(PrimitiveWrenches(contacts, Frame(0.4)), task), base, 1e-12);
}

TEST(TaskRhoLp, NotForceClosureGivesZeroAndNegativeSigned) {
  const Task task = Standard()[0];
  // All contacts on the top face of a box (normals -z): no upward force.
  std::vector<Contact> top;
  for (double x : {-0.05, 0.05}) {
    for (double y : {-0.05, 0.05}) {
      Contact c;
      c.position = Eigen::Vector3d(x, y, 0.1);
      c.normal = -Eigen::Vector3d::UnitZ();
      top.push_back(c);
    }
  }
  const WrenchMatrix w = PrimitiveWrenches(top, Frame(0.15));
  EXPECT_EQ(TaskRhoLp(w, task), 0.0);
  const TaskQuality quality = EvaluateTask(w, task);
  EXPECT_EQ(quality.rho, 0.0);
  EXPECT_LT(quality.signed_quality, 0.0);
  EXPECT_NEAR(-quality.signed_quality, ClpDistancePlus(w, task), 1e-9);
  // Too few wrenches; and the origin exactly on the boundary (d+ = 0, rho = 0).
  EXPECT_EQ(TaskRhoLp(CrossPolytope(1.0).leftCols(6), task), 0.0);
  WrenchMatrix shifted = CrossPolytope(1.0);
  shifted.colwise() += Eigen::Matrix<double, 6, 1>::Constant(1.0 / 6.0);
  EXPECT_EQ(TaskRhoLp(shifted, task), 0.0);
  EXPECT_NEAR(TaskDistancePlus(shifted, task), 0.0, 1e-12);
}

TEST(TaskRhoLp, DegenerateSetsMatchClp) {
  // Every wrench three times, plus a box grasp with grids of coplanar contacts:
  // highly degenerate LPs (many ties in the ratio tests).
  const TaskLibrary tasks = Standard();
  std::mt19937_64 rng(31);
  const WrenchMatrix base = RandomGraspWrenches(6, &rng);
  const WrenchMatrix tripled = UniteWrenches(UniteWrenches(base, base), base);
  const WrenchMatrix box = PrimitiveWrenches(BoxGridContacts(), Frame(0.15));
  for (const WrenchMatrix* w : {&tripled, &box, &base}) {
    for (const Task& task : tasks) {
      const double lp = TaskRhoLp(*w, task);
      EXPECT_GT(lp, 0.0);
      EXPECT_LT(RelativeDifference(lp, ClpRho(*w, task)), 1e-9) << task.name;
    }
  }
  EXPECT_NEAR(TaskRhoLp(tripled, tasks[2]), TaskRhoLp(base, tasks[2]), 1e-12);
}

// Wrench sets for the warm-start tests, one per kind: random grasps of several sizes (some
// not force closure), repeated wrenches, coplanar grids on a box, contacts on one face only
// (no closure, negative signed quality), the origin exactly on the boundary, too few
// wrenches, and a cross-polytope with its closed form.
struct WrenchCase {
  std::string name;
  WrenchMatrix wrenches;
};

std::vector<WrenchCase> WarmStartCases() {
  std::vector<WrenchCase> cases;
  std::mt19937_64 rng(41);
  for (int trial = 0; trial < 16; ++trial) {
    const int contacts = 3 + trial % 8;
    cases.push_back({"random" + std::to_string(trial) + "_" + std::to_string(contacts),
                     RandomGraspWrenches(contacts, &rng)});
  }
  const WrenchMatrix base = RandomGraspWrenches(6, &rng);
  cases.push_back({"tripled", UniteWrenches(UniteWrenches(base, base), base)});
  // The grid of one face moved to the top face z = 0.1 (normals -z): no upward force.
  const std::vector<Contact> grid = BoxGridContacts();
  std::vector<Contact> top(grid.begin(), grid.begin() + 9);
  for (Contact& c : top) {
    c.position = Eigen::Vector3d(c.position.y(), c.position.z(), 0.1);
    c.normal = -Eigen::Vector3d::UnitZ();
  }
  cases.push_back({"box_grid", PrimitiveWrenches(BoxGridContacts(), Frame(0.15))});
  cases.push_back({"top_face_only", PrimitiveWrenches(top, Frame(0.15))});
  WrenchMatrix shifted = CrossPolytope(1.0);
  shifted.colwise() += Eigen::Matrix<double, 6, 1>::Constant(1.0 / 6.0);
  cases.push_back({"origin_on_boundary", shifted});
  cases.push_back({"six_wrenches", CrossPolytope(1.0).leftCols(6)});
  cases.push_back({"cross_polytope", CrossPolytope(0.5)});
  return cases;
}

// Warm and cold agree to 1e-9 relative to the larger of the value and the wrench scale.
void ExpectSameRho(double warm, double cold, const WrenchMatrix& w, const std::string& what) {
  const double scale = w.cols() > 0 ? w.colwise().norm().maxCoeff() : 1.0;
  EXPECT_LE(std::abs(warm - cold), 1e-9 * std::max(std::abs(cold), scale)) << what;
  EXPECT_EQ(warm > 0.0, cold > 0.0) << what;
}

TEST(QDistanceSolver, TasksOfOneGraspEqualTheColdSolveAndClp) {
  const TaskLibrary tasks = Standard();
  QDistanceSolver one_by_one;  // every task separately, the sets one after the other
  QDistanceSolver together;    // all tasks in one call
  int closures = 0;
  int non_closures = 0;
  for (const WrenchCase& c : WarmStartCases()) {
    const std::vector<double> cold = TaskRhoLp(c.wrenches, tasks);
    const std::vector<double> warm = together.Rho(c.wrenches, tasks);
    ASSERT_EQ(warm.size(), tasks.size());
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      const std::string what = c.name + " " + tasks[t].name;
      ExpectSameRho(warm[t], cold[t], c.wrenches, what);
      const TaskQuality quality = one_by_one.Evaluate(c.wrenches, tasks[t]);
      ExpectSameRho(quality.rho, cold[t], c.wrenches, what);
      const TaskQuality expected = EvaluateTask(c.wrenches, tasks[t]);
      EXPECT_EQ(quality.signed_quality > 0.0, expected.signed_quality > 0.0) << what;
      EXPECT_NEAR(quality.signed_quality, expected.signed_quality,
                  1e-9 * std::max(1.0, std::abs(expected.signed_quality)))
          << what;
      if (c.wrenches.cols() >= 7) {
        EXPECT_LE(std::abs(quality.rho - ClpRho(c.wrenches, tasks[t])),
                  1e-9 * std::max(1.0, quality.rho))
            << what;
      }
      // Asking again for the same task is answered from the cache.
      EXPECT_EQ(one_by_one.Rho(c.wrenches, tasks[t]), quality.rho) << what;
      closures += quality.rho > 0.0;
      non_closures += quality.rho == 0.0;
      if (quality.rho == 0.0) {
        // The origin on the boundary of co(W) (d+ = 0) gives 0, otherwise negative.
        EXPECT_LE(quality.signed_quality, 0.0) << what;
        if (c.name == "top_face_only") {
          EXPECT_LT(quality.signed_quality, 0.0) << what;
        }
      }
    }
  }
  EXPECT_GT(closures, 30);
  EXPECT_GT(non_closures, 12);
  // The background vertices are shared: most of the later tasks' vertices were cached.
  EXPECT_GT(one_by_one.stats().cached, one_by_one.stats().lps);
}

// The box-pair contacts' wrenches (R_max 0.1436, as in the benchmark).
WrenchMatrix BoxPairWrenches(int num_contacts) {
  return PrimitiveWrenches(test::BoxPairContacts(num_contacts), Frame(0.1436));
}

// A force-closure grasp of @p contacts random sphere contacts with row @p axis of its
// wrenches scaled by @p factor: co(W) thin along e_axis, so that the background vertex
// +-delta e_axis has the largest gauge and decides rho.
WrenchMatrix ThinAlong(int axis, double factor, int contacts, std::mt19937_64* rng) {
  while (true) {
    WrenchMatrix w = RandomGraspWrenches(contacts, rng);
    if (!(TaskRhoLp(w, Standard()[3]) > 0.0)) continue;
    w.row(axis) *= factor;
    return w;
  }
}

// The vertices of @p task longer than its background (the ones that usually decide rho).
Task LongVerticesOnly(const Task& task) {
  const double longest = task.vertices.colwise().norm().maxCoeff();
  std::vector<Eigen::Index> keep;
  for (Eigen::Index k = 0; k < task.vertices.cols(); ++k) {
    if (task.vertices.col(k).norm() > 0.5 * longest) keep.push_back(k);
  }
  Task only{task.name + "_long", WrenchMatrix(6, static_cast<Eigen::Index>(keep.size()))};
  for (std::size_t k = 0; k < keep.size(); ++k) only.vertices.col(k) = task.vertices.col(keep[k]);
  return only;
}

// rho by Clp from the gauge LPs min{1^T lambda : W lambda = q_k, lambda >= 0} (the LP form
// this library solves): 1 / max_k gauge, 0 if some q_k is outside the cone of W. (On the
// box-pair sets Clp is no reference: its ray-shooting LPs of ClpRho are not proven optimal
// and its gauges come out up to 14 % too large, where our LPs and the full qhull hull agree
// to 1e-9; those sets are checked against the hull.)
double ClpRhoByGauges(const WrenchMatrix& w, const Task& task) {
  double largest = 0.0;
  for (Eigen::Index k = 0; k < task.vertices.cols(); ++k) {
    double gauge = 0.0;
    bool infeasible = false;
    const Eigen::VectorXd q = task.vertices.col(k);
    if (!test::ClpSolveEquality(w, q, Eigen::VectorXd::Ones(w.cols()), &gauge, &infeasible)) {
      return infeasible ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    }
    largest = std::max(largest, gauge);
  }
  return largest > 0.0 ? 1.0 / largest : 0.0;
}

// rho with vertices skipped by upper bounds (TaskRhoLp, QDistanceSolver) equals rho with every
// vertex LP solved (internal::TaskRhoAllVertices) and Clp, on random grasps (small and of
// two-hand size), repeated wrenches, box grids and box pairs, sets without closure, the
// origin on the boundary, too few wrenches, sets thin along one axis (a background vertex
// decides), for every standard task, a custom task, and all tasks in one call.
TEST(TaskRhoLp, SkippingVerticesEqualsSolvingAllAndClp) {
  TaskLibrary tasks = Standard();
  WrenchMatrix custom_vertices(6, 3);
  custom_vertices << 0.3, -0.2, 0.0,  //
      1.0, 0.8, 0.5,                  //
      0.4, -0.6, 0.9,                 //
      0.0, 0.7, -0.3,                 //
      0.2, 0.0, 0.6,                  //
      -0.5, 0.3, 0.8;
  tasks.push_back(MakeCustomTask("custom", custom_vertices, 0.2));
  std::vector<WrenchCase> cases = WarmStartCases();
  std::mt19937_64 rng(53);
  for (int trial = 0; trial < 6; ++trial) {
    cases.push_back({"random14_" + std::to_string(trial), RandomGraspWrenches(14, &rng)});
  }
  cases.push_back({"box_pairs_6", BoxPairWrenches(6)});
  cases.push_back({"box_pairs_14", BoxPairWrenches(14)});
  cases.push_back({"box_pairs_14_twice", UniteWrenches(BoxPairWrenches(14), BoxPairWrenches(14))});
  for (int axis = 0; axis < 6; ++axis) {
    cases.push_back({"thin_" + std::to_string(axis), ThinAlong(axis, 0.02, 10, &rng)});
  }
  QDistanceSolver solver;
  int closures = 0;
  int non_closures = 0;
  for (const WrenchCase& c : cases) {
    const std::vector<double> all = internal::TaskRhoAllVertices(c.wrenches, tasks);
    const std::vector<double> together = TaskRhoLp(c.wrenches, tasks);
    ASSERT_EQ(all.size(), tasks.size());
    ASSERT_EQ(together.size(), tasks.size());
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      const std::string what = c.name + " " + tasks[t].name;
      const double one = TaskRhoLp(c.wrenches, tasks[t]);
      ExpectSameRho(one, all[t], c.wrenches, what);
      ExpectSameRho(together[t], all[t], c.wrenches, what + " (all tasks at once)");
      ExpectSameRho(solver.Rho(c.wrenches, tasks[t]), all[t], c.wrenches, what + " (solver)");
      if (c.name.rfind("box_pairs", 0) == 0) {
        const double hull = TaskRhoFromHull(ComputeHullFacets(c.wrenches), tasks[t]);
        EXPECT_LT(RelativeDifference(one, hull), 1e-9) << what;
      } else if (c.wrenches.cols() >= 7) {
        EXPECT_LE(std::abs(one - ClpRhoByGauges(c.wrenches, tasks[t])), 1e-9 * std::max(1.0, one))
            << what;
      }
      closures += one > 0.0;
      non_closures += one == 0.0;
    }
  }
  EXPECT_GT(closures, 100);
  EXPECT_GT(non_closures, 20);
  // Vertices were skipped (by a bound LP, or by a bound kept from an earlier task).
  const QDistanceSolver::Stats stats = solver.stats();
  EXPECT_GT(stats.skipped, stats.lps / 2);
  EXPECT_GT(stats.bound_lps, 0);
}

// T4 on grasps thin along fx, fz or tau_z (the axes its long vertices e_fy +- e_tx +- e_ty do
// not touch): the background vertex along that axis decides rho (rho is below what the long
// vertices alone give), so it must not be skipped; skipping it would give the long vertices'
// value. On general grasps the background vertices are skipped.
TEST(TaskRhoLp, ABackgroundVertexThatDecidesIsSolved) {
  const Task t4 = Standard()[3];
  const Task long_only = LongVerticesOnly(t4);
  ASSERT_EQ(long_only.vertices.cols(), 4);
  std::mt19937_64 rng(59);
  for (const int axis : {0, 2, 5}) {
    for (const double factor : {0.005, 0.02}) {
      const WrenchMatrix w = ThinAlong(axis, factor, 12, &rng);
      const std::string what = "axis " + std::to_string(axis) + " x" + std::to_string(factor);
      QDistanceSolver solver;
      const double rho = solver.Rho(w, t4);
      const double clp = ClpRhoByGauges(w, t4);
      ASSERT_GT(clp, 0.0) << what;
      EXPECT_LE(std::abs(rho - clp), 1e-9 * std::max(1.0, clp)) << what;
      ExpectSameRho(rho, internal::TaskRhoAllVertices(w, {t4})[0], w, what);
      // A background vertex decides: the long vertices alone allow a larger rho.
      EXPECT_GT(ClpRhoByGauges(w, long_only), 1.5 * clp) << what;
      EXPECT_GT(solver.stats().lps, 4) << what;  // more than the four long vertices solved
    }
  }
  // A general grasp: only the four long vertices are solved, the 12 background skipped.
  std::mt19937_64 rng_general(61);
  for (int trial = 0; trial < 5; ++trial) {
    const WrenchMatrix w = RandomGraspWrenches(14, &rng_general);
    QDistanceSolver solver;
    const double rho = solver.Rho(w, t4);
    if (!(rho > 0.0)) continue;
    EXPECT_EQ(solver.stats().lps + solver.stats().skipped, 16) << trial;
    EXPECT_GE(solver.stats().skipped, 10) << trial;
  }
}

// Every gauge TaskRhoLp keeps for a vertex it did not solve is an upper bound on the exact
// gauge (each vertex LP solved on its own, cold): the bound LPs' and the bounds derived
// without an LP from the exact gauges (q = t m + r, gauge sublinear). On random grasps, box
// pairs and sets thin along each axis, for the standard tasks one by one and all at once, and
// a custom task; most of T4's background vertices on general grasps are bounded without an LP.
TEST(TaskRhoLp, EveryKeptBoundIsAboveTheExactGauge) {
  TaskLibrary tasks = Standard();
  WrenchMatrix custom_vertices(6, 4);
  custom_vertices << 0.3, -0.2, 0.0, 0.1,  //
      1.0, 0.8, 0.5, 0.9,                  //
      0.4, -0.6, 0.9, 0.0,                 //
      0.0, 0.7, -0.3, 0.2,                 //
      0.2, 0.0, 0.6, -0.4,                 //
      -0.5, 0.3, 0.8, 0.1;
  tasks.push_back(MakeCustomTask("custom", custom_vertices, 0.2));
  std::vector<WrenchCase> cases;
  std::mt19937_64 rng(67);
  for (int trial = 0; trial < 12; ++trial) {
    cases.push_back({"random14_" + std::to_string(trial), RandomGraspWrenches(14, &rng)});
    cases.push_back({"random7_" + std::to_string(trial), RandomGraspWrenches(7, &rng)});
  }
  cases.push_back({"box_pairs_14", BoxPairWrenches(14)});
  cases.push_back({"box_pairs_8", BoxPairWrenches(8)});
  for (int axis = 0; axis < 6; ++axis) {
    cases.push_back({"thin_" + std::to_string(axis), ThinAlong(axis, 0.05, 10, &rng)});
  }
  long derived = 0;
  long bounds = 0;
  long t4_derived = 0;
  int t4_closures = 0;
  for (const WrenchCase& c : cases) {
    std::vector<std::vector<Task>> calls = {tasks};
    for (const Task& task : tasks) calls.push_back({task});
    for (const std::vector<Task>& call : calls) {
      const internal::VertexGauges kept = internal::TaskVertexGauges(c.wrenches, call);
      const std::string what = c.name + " " + (call.size() == 1 ? call[0].name : "all");
      derived += kept.derived;
      if (call.size() == 1 && call[0].name == "T4" && TaskRhoLp(c.wrenches, call[0]) > 0.0) {
        t4_derived += kept.derived;
        ++t4_closures;
      }
      for (std::size_t u = 0; u < kept.vertices.size(); ++u) {
        if (kept.exact[u] || !std::isfinite(kept.gauges[u])) continue;
        ++bounds;
        internal::DenseSimplex simplex(c.wrenches, Eigen::VectorXd::Ones(c.wrenches.cols()));
        ASSERT_EQ(simplex.Solve(kept.vertices[u]), internal::SimplexStatus::kOptimal)
            << what << " vertex " << u;
        EXPECT_GE(kept.gauges[u], simplex.objective() * (1.0 - 1e-9)) << what << " vertex " << u;
      }
    }
  }
  EXPECT_GT(bounds, 500);
  EXPECT_GT(derived, 100);
  // T4 on force-closure grasps: +e_fy from the four long vertices, and +-e_tx, +-e_ty from
  // them and -e_fy, usually.
  ASSERT_GT(t4_closures, 10);
  EXPECT_GT(t4_derived, 3 * t4_closures);
}

// TaskRhoLp keeps memory between calls but no results: a set evaluated after others gives
// what it gave first, to the bit (the other sets of other sizes, closure or not).
TEST(TaskRhoLp, NoResultCarriesOverBetweenCalls) {
  const TaskLibrary tasks = Standard();
  std::mt19937_64 rng(73);
  std::vector<WrenchMatrix> sets;
  for (int k = 0; k < 8; ++k) sets.push_back(RandomGraspWrenches(4 + k, &rng));
  sets.push_back(BoxPairWrenches(14));
  std::vector<std::vector<double>> first;
  for (const WrenchMatrix& w : sets) first.push_back(TaskRhoLp(w, tasks));
  for (int round = 0; round < 2; ++round) {
    for (std::size_t k = sets.size(); k-- > 0;) {
      EXPECT_EQ(TaskRhoLp(sets[k], tasks), first[k]) << k;
      for (std::size_t t = 0; t < tasks.size(); ++t) {
        EXPECT_EQ(TaskRhoLp(sets[k], tasks[t]), TaskRhoLp(sets[k], tasks[t])) << k;
      }
    }
  }
}

TEST(QDistanceSolver, PairsSharingOneHandEqualTheColdSolve) {
  // A row of pairs: one hand's wrenches first, the other hand's varying (its size too, so
  // that some suggested bases name columns that do not exist).
  const TaskLibrary tasks = Standard();
  std::mt19937_64 rng(43);
  int closures = 0;
  int pairs = 0;
  for (int row = 0; row < 4; ++row) {
    const WrenchMatrix shared = RandomGraspWrenches(2 + row, &rng);
    QDistanceSolver all_tasks;
    QDistanceSolver one_task;
    for (int column = 0; column < 12; ++column) {
      const int other = column % 5 == 4 ? 1 + column % 3 : 3;
      const WrenchMatrix w = UniteWrenches(shared, RandomGraspWrenches(other, &rng));
      const std::vector<double> cold = TaskRhoLp(w, tasks);
      const std::vector<double> warm = all_tasks.Rho(w, tasks);
      for (std::size_t t = 0; t < tasks.size(); ++t) {
        ExpectSameRho(warm[t], cold[t], w, std::to_string(row) + "/" + std::to_string(column));
      }
      const double warm_t4 = one_task.Rho(w, tasks[3]);
      ExpectSameRho(warm_t4, TaskRhoLp(w, tasks[3]), w, "T4");
      EXPECT_LE(std::abs(warm_t4 - ClpRho(w, tasks[3])), 1e-9 * std::max(1.0, warm_t4));
      closures += warm_t4 > 0.0;
      ++pairs;
    }
    EXPECT_GT(all_tasks.stats().suggested_bases, 0);
    EXPECT_GT(one_task.stats().suggested_bases, 0);
  }
  EXPECT_GT(closures, pairs / 4);
  EXPECT_LT(closures, pairs);
}

// RhoPair (warm start from the shared hand's bases) equals the cold solve of the united set
// and Clp, along rows of pairs with the other hand's size varying, closure or not.
TEST(QDistanceSolver, RhoPairEqualsTheColdSolveAndClp) {
  const TaskLibrary tasks = Standard();
  std::mt19937_64 rng(47);
  int closures = 0;
  int pairs = 0;
  long hand_starts = 0;
  for (int row = 0; row < 4; ++row) {
    const WrenchMatrix shared = RandomGraspWrenches(3 + row, &rng);
    QDistanceSolver all_tasks;
    QDistanceSolver one_task;
    for (int column = 0; column < 10; ++column) {
      const WrenchMatrix other = RandomGraspWrenches(column % 4 == 3 ? 1 + column % 3 : 4, &rng);
      const WrenchMatrix w = UniteWrenches(shared, other);
      const std::vector<double> cold = TaskRhoLp(w, tasks);
      const std::vector<double> warm = all_tasks.RhoPair(shared, other, tasks);
      ASSERT_EQ(warm.size(), cold.size());
      for (std::size_t t = 0; t < tasks.size(); ++t) {
        ExpectSameRho(warm[t], cold[t], w, std::to_string(row) + "/" + std::to_string(column));
      }
      const double warm_t4 = one_task.RhoPair(shared, other, tasks[3]);
      ExpectSameRho(warm_t4, TaskRhoLp(w, tasks[3]), w, "T4");
      EXPECT_LE(std::abs(warm_t4 - ClpRho(w, tasks[3])), 1e-9 * std::max(1.0, warm_t4));
      closures += warm_t4 > 0.0;
      ++pairs;
    }
    hand_starts += all_tasks.stats().hand_starts + one_task.stats().hand_starts;
  }
  EXPECT_GT(closures, pairs / 4);
  EXPECT_LT(closures, pairs);
  EXPECT_GT(hand_starts, 0);  // the shared hand's bases were used
}

TEST(QDistanceSolver, ResetAndMoveKeepResults) {
  const TaskLibrary tasks = Standard();
  std::mt19937_64 rng(47);
  const WrenchMatrix w = RandomGraspWrenches(7, &rng);
  QDistanceSolver solver;
  const double first = solver.Rho(w, tasks[4]);
  QDistanceSolver moved = std::move(solver);
  EXPECT_EQ(moved.Rho(w, tasks[4]), first);
  // A moved-from solver starts cold.
  ExpectSameRho(solver.Rho(w, tasks[4]), first, w, "moved-from");
  moved.Reset();
  EXPECT_EQ(moved.stats().lps, 0);
  ExpectSameRho(moved.Rho(w, tasks[4]), TaskRhoLp(w, tasks[4]), w, "after reset");
}

TEST(TaskRhoLp, ConcurrentCallsGiveTheSameResults) {
  std::mt19937_64 rng(37);
  const TaskLibrary tasks = Standard();
  std::vector<WrenchMatrix> sets;
  for (int i = 0; i < 20; ++i) sets.push_back(RandomGraspWrenches(8, &rng));
  auto run = [&](std::vector<double>* out) {
    for (const WrenchMatrix& w : sets) {
      for (const Task& task : tasks) out->push_back(EvaluateTask(w, task).signed_quality);
    }
  };
  std::vector<double> serial, a, b;
  run(&serial);
  std::thread t1(run, &a);
  std::thread t2(run, &b);
  t1.join();
  t2.join();
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

// Contacts of eight Barrett BH8-280 hypotheses on the 1.20 m beam (config/objects/beam.yaml,
// the primitive pre-planner, 100 hypotheses, as bench_planning's teams use them): hypothesis
// index, position and inward normal; friction 0.4, 8 cone edges, frame centre 0, R_max
// 0.60415229867972864.
struct BeamContact {
  int hypothesis;
  double position[3];
  double normal[3];
};
const BeamContact kBeamContacts[] = {
    {1,
     {0.085000000000157394, 0.050000000000000003, -0.050000000000000003},
     {0, -0.70710678118654746, 0.70710678118654746}},
    {1, {0.084999999999749498, -0.034012565271277384, -0.050000000000000003}, {0, 0, 1}},
    {1, {0.064999999999748037, -0.034012565271179469, -0.050000000000000003}, {0, 0, 1}},
    {1,
     {0.1229508196719864, 0.050000000000000003, -0.050000000000000003},
     {0, -0.70710678118654746, 0.70710678118654746}},
    {1, {0.13500000000026208, -0.034012565271189878, -0.050000000000000003}, {0, 0, 1}},
    {1, {0.11500000000026328, -0.034012565271287348, -0.050000000000000003}, {0, 0, 1}},
    {1,
     {0.08999999999990127, 0.050000000000000003, 0.050000000000000003},
     {0, -0.70710678118654746, -0.70710678118654746}},
    {1, {0.10999999999948953, -0.034012565271253931, 0.050000000000000003}, {0, 0, -1}},
    {1, {0.089999999999492764, -0.034012565271156404, 0.050000000000000003}, {0, 0, -1}},
    {32,
     {-0.16723323070724083, -0.050000000000000003, 0.050000000000000003},
     {0, 0.70710678118654746, -0.70710678118654746}},
    {32, {-0.16500000000025261, 0.034012565271274164, 0.050000000000000003}, {0, 0, -1}},
    {32, {-0.18500000000025268, 0.034012565271176604, 0.050000000000000003}, {0, 0, -1}},
    {32,
     {-0.13500000000014722, -0.050000000000000003, 0.050000000000000003},
     {0, 0.70710678118654746, -0.70710678118654746}},
    {32, {-0.11499999999973692, 0.034012565271195103, 0.050000000000000003}, {0, 0, -1}},
    {32, {-0.13499999999973694, 0.03401256527129267, 0.050000000000000003}, {0, 0, -1}},
    {32,
     {-0.15243890044025626, -0.050000000000000003, -0.050000000000000003},
     {0, 0.70710678118654746, 0.70710678118654746}},
    {32, {-0.14000000000051027, 0.034012565271250156, -0.050000000000000003}, {0, 0, 1}},
    {32, {-0.16000000000051023, 0.034012565271152213, -0.050000000000000003}, {0, 0, 1}},
    {55,
     {0.078668408637024179, 0.050000000000000003, 0.050000000000000003},
     {0, -0.70710678118654746, -0.70710678118654746}},
    {55, {0.084999999999746861, 0.050000000000000003, -0.034012565271269737}, {0, -1, 0}},
    {55, {0.064999999999745484, 0.050000000000000003, -0.034012565271171823}, {0, -1, 0}},
    {55,
     {0.114999999999853, 0.050000000000000003, 0.050000000000000003},
     {0, -0.70710678118654746, -0.70710678118654746}},
    {55, {0.13500000000026202, 0.050000000000000003, -0.034012565271195276}, {0, -1, 0}},
    {55, {0.11500000000026053, 0.050000000000000003, -0.034012565271293191}, {0, -1, 0}},
    {55,
     {0.089999999999901381, -0.050000000000000003, 0.050000000000000003},
     {0, 0.70710678118654746, -0.70710678118654746}},
    {55, {0.10999999999948953, -0.050000000000000003, -0.034012565271253931}, {0, 1, 0}},
    {55, {0.089999999999492764, -0.050000000000000003, -0.034012565271156404}, {0, 1, 0}},
    {4,
     {0.014999999999842584, -0.050000000000000003, -0.050000000000000003},
     {0, 0.70710678118654746, 0.70710678118654746}},
    {4, {0.035000000000252718, 0.034012565271179629, -0.050000000000000003}, {0, 0, 1}},
    {4, {0.0150000000002527, 0.034012565271277183, -0.050000000000000003}, {0, 0, 1}},
    {4,
     {-0.01969224710068973, -0.050000000000000003, -0.050000000000000003},
     {0, 0.70710678118654746, 0.70710678118654746}},
    {4, {-0.015000000000263025, 0.034012565271263263, -0.050000000000000003}, {0, 0, 1}},
    {4, {-0.035000000000263154, 0.034012565271165703, -0.050000000000000003}, {0, 0, 1}},
    {4,
     {0.0048979168337041079, -0.050000000000000003, 0.050000000000000003},
     {0, 0.70710678118654746, -0.70710678118654746}},
    {4, {0.010000000000510045, 0.034012565271149701, 0.050000000000000003}, {0, 0, -1}},
    {4, {-0.0099999999994898614, 0.034012565271247651, 0.050000000000000003}, {0, 0, -1}},
    {33,
     {0.16723323070724105, 0.050000000000000003, -0.050000000000000003},
     {0, -0.70710678118654746, 0.70710678118654746}},
    {33, {0.18500000000025257, 0.050000000000000003, 0.034012565271176971}, {0, -1, 0}},
    {33, {0.16500000000025272, 0.050000000000000003, 0.034012565271274518}, {0, -1, 0}},
    {33,
     {0.13500000000014711, 0.050000000000000003, -0.050000000000000003},
     {0, -0.70710678118654746, 0.70710678118654746}},
    {33, {0.134999999999737, 0.050000000000000003, 0.034012565271284524}, {0, -1, 0}},
    {33, {0.11499999999973698, 0.050000000000000003, 0.034012565271186963}, {0, -1, 0}},
    {33,
     {0.15243890044025687, -0.050000000000000003, -0.050000000000000003},
     {0, 0.70710678118654746, 0.70710678118654746}},
    {33, {0.16000000000051018, -0.050000000000000003, 0.034012565271148695}, {0, 1, 0}},
    {33, {0.14000000000051016, -0.050000000000000003, 0.034012565271246617}, {0, 1, 0}},
    {47,
     {0.12784873650588247, -0.050000000000000003, -0.050000000000000003},
     {0, 0.70710678118654746, 0.70710678118654746}},
    {47, {0.13499999999974732, -0.050000000000000003, 0.034012565271245437}, {0, 1, 0}},
    {47, {0.11499999999974742, -0.050000000000000003, 0.034012565271147883}, {0, 1, 0}},
    {47,
     {0.16499999999985271, -0.050000000000000003, -0.050000000000000003},
     {0, 0.70710678118654746, 0.70710678118654746}},
    {47, {0.18500000000026295, -0.050000000000000003, 0.034012565271195089}, {0, 1, 0}},
    {47, {0.16500000000026294, -0.050000000000000003, 0.034012565271292636}, {0, 1, 0}},
    {47,
     {0.14754098360646017, 0.050000000000000003, -0.050000000000000003},
     {0, -0.70710678118654746, 0.70710678118654746}},
    {47, {0.15999999999948983, 0.050000000000000003, 0.034012565271252009}, {0, -1, 0}},
    {47, {0.13999999999948998, 0.050000000000000003, 0.034012565271154073}, {0, -1, 0}},
    {90,
     {0.22131147540999108, -0.050000000000000003, -0.050000000000000003},
     {0, 0.70710678118654746, 0.70710678118654746}},
    {90, {0.23499999999974741, -0.050000000000000003, 0.034012565271252751}, {0, 1, 0}},
    {90, {0.21499999999974728, -0.050000000000000003, 0.034012565271155197}, {0, 1, 0}},
    {90,
     {0.26499999999985291, -0.050000000000000003, -0.050000000000000003},
     {0, 0.70710678118654746, 0.70710678118654746}},
    {90, {0.28500000000026304, -0.050000000000000003, 0.034012565271195082}, {0, 1, 0}},
    {90, {0.26500000000026314, -0.050000000000000003, 0.034012565271292643}, {0, 1, 0}},
    {90,
     {0.23999999999990129, 0.050000000000000003, -0.050000000000000003},
     {0, -0.70710678118654746, 0.70710678118654746}},
    {90, {0.25999999999948986, 0.050000000000000003, 0.034012565271251682}, {0, -1, 0}},
    {90, {0.23999999999948995, 0.050000000000000003, 0.03401256527115374}, {0, -1, 0}},
    {92,
     {-0.31499999999984241, 0.050000000000000003, 0.050000000000000003},
     {0, -0.70710678118654746, -0.70710678118654746}},
    {92, {-0.31500000000025202, 0.050000000000000003, -0.034012565271276614}, {0, -1, 0}},
    {92, {-0.33500000000025265, 0.050000000000000003, -0.03401256527117949}, {0, -1, 0}},
    {92,
     {-0.28500000000014714, 0.050000000000000003, 0.050000000000000003},
     {0, -0.70710678118654746, -0.70710678118654746}},
    {92, {-0.26499999999973645, 0.050000000000000003, -0.034012565271189468}, {0, -1, 0}},
    {92, {-0.28499999999973635, 0.050000000000000003, -0.034012565271286641}, {0, -1, 0}},
    {92,
     {-0.31000000000009886, -0.050000000000000003, 0.050000000000000003},
     {0, 0.70710678118654746, -0.70710678118654746}},
    {92, {-0.29000000000051507, -0.050000000000000003, -0.034012565271254708}, {0, 1, 0}},
    {92, {-0.31000000000051298, -0.050000000000000003, -0.034012565271156467}, {0, 1, 0}},
};

WrenchMatrix BeamTeamWrenches(const std::vector<int>& hypotheses) {
  WrenchFrame frame;
  frame.max_radius = 0.60415229867972864;
  std::vector<Contact> contacts;
  for (const int h : hypotheses) {
    for (const BeamContact& b : kBeamContacts) {
      if (b.hypothesis != h) continue;
      Contact c;
      c.position = Eigen::Vector3d(b.position[0], b.position[1], b.position[2]);
      c.normal = Eigen::Vector3d(b.normal[0], b.normal[1], b.normal[2]);
      c.friction = 0.4;
      contacts.push_back(c);
    }
  }
  return PrimitiveWrenches(contacts, frame);
}

// Triples of beam hypotheses (216 wrenches, force closure) and a background vertex of T4
// whose gauge LP, solved cold, once ended "unbounded" in phase 1 (reduced costs drifted by
// 1e-3 over 16 pivots; no artificial was basic any more), so that TaskRhoLp of the one-vertex
// task gave 0. Every vertex of T4, alone, must give the hull's value; the full task too (to
// 1e-7: on these sets of many coplanar wrenches qhull's merged facets are off by up to 6e-9).
TEST(TaskRhoLp, ColdOneVertexTasksOnBeamTriplesMatchTheHull) {
  struct Case {
    std::vector<int> hypotheses;
    int vertex;  // the vertex of T4 that failed
  };
  const Case cases[] = {{{1, 32, 55}, 0}, {{4, 33, 92}, 5}, {{4, 47, 92}, 5}, {{4, 90, 92}, 5}};
  const Task t4 = Standard()[3];
  for (const Case& c : cases) {
    const WrenchMatrix w = BeamTeamWrenches(c.hypotheses);
    const std::string what = "beam " + std::to_string(c.hypotheses[0]) + " " +
                             std::to_string(c.hypotheses[1]) + " " +
                             std::to_string(c.hypotheses[2]);
    ASSERT_EQ(w.cols(), 216) << what;
    const HullFacets hull = ComputeHullFacets(w);
    const double full = TaskRhoLp(w, t4);
    ASSERT_GT(full, 0.0) << what;
    EXPECT_LT(RelativeDifference(full, TaskRhoFromHull(hull, t4)), 1e-7) << what;
    {
      internal::DenseSimplex simplex(w, Eigen::VectorXd::Ones(w.cols()));
      EXPECT_EQ(simplex.Solve(t4.vertices.col(c.vertex)), internal::SimplexStatus::kOptimal)
          << what;
    }
    for (Eigen::Index k = 0; k < t4.vertices.cols(); ++k) {
      const Task one{"one", t4.vertices.col(k)};
      const double single = TaskRhoLp(w, one);
      EXPECT_GE(single, full * (1.0 - 1e-12)) << what << " vertex " << k;
      EXPECT_LT(RelativeDifference(single, TaskRhoFromHull(hull, one)), 1e-7)
          << what << " vertex " << k;
    }
  }
}

// The optimum of SolveVertexGauges for wrench set @p w and vertex @p q is a basis: distinct
// columns, x = B^-1 q >= 0 with 1^T x = gauge, duals y with y^T q = gauge and W^T y <= 1,
// and the inverse of B.
void ExpectOptimalBasis(const WrenchMatrix& w, const Eigen::Matrix<double, 6, 1>& q,
                        const VertexGauge& g, const std::string& what) {
  ASSERT_TRUE(g.optimal) << what;
  Eigen::Matrix<double, 6, 6> b;
  for (int r = 0; r < 6; ++r) {
    ASSERT_GE(g.basis[r], 0) << what;
    ASSERT_LT(g.basis[r], w.cols()) << what;
    for (int u = 0; u < r; ++u) ASSERT_NE(g.basis[u], g.basis[r]) << what;
    b.col(r) = w.col(g.basis[r]);
  }
  const Eigen::Matrix<double, 6, 1> x = b.fullPivLu().solve(q);
  EXPECT_GE(x.minCoeff(), -1e-9) << what;
  EXPECT_NEAR(x.sum(), g.gauge, 1e-9 * g.gauge) << what;
  EXPECT_NEAR(g.duals.dot(q), g.gauge, 1e-9 * g.gauge) << what;
  EXPECT_LE((w.transpose() * g.duals).maxCoeff(), 1.0 + 1e-9) << what;
  EXPECT_LT((g.inverse * b - Eigen::Matrix<double, 6, 6>::Identity()).lpNorm<Eigen::Infinity>(),
            1e-9)
      << what;
}

// A triple's vertex LPs started from the optimal bases of a pair it contains (primal
// feasible: the added columns start at 0) give the cold gauges, and so does a start that
// is neither primal nor dual feasible (it falls back). Beam hypotheses, T4.
TEST(SolveVertexGauges, StartsFromASubsetsBasesGiveTheColdGauges) {
  const Task t4 = Standard()[3];
  const int triples[][3] = {{1, 32, 55}, {4, 33, 92}, {4, 47, 92}, {90, 92, 4}};
  int started = 0;
  for (const auto& t : triples) {
    const std::string what =
        "beam " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]);
    const WrenchMatrix pair = BeamTeamWrenches({t[0], t[1]});
    const WrenchMatrix triple = UniteWrenches(pair, BeamTeamWrenches({t[2]}));
    const std::vector<VertexGauge> of_pair = SolveVertexGauges(pair, t4.vertices, {});
    const std::vector<VertexGauge> cold = SolveVertexGauges(triple, t4.vertices, {});
    std::vector<VertexGauge> starts(t4.vertices.cols());
    std::vector<VertexGauge> bad = starts;
    ASSERT_EQ(of_pair.size(), static_cast<std::size_t>(t4.vertices.cols()));
    for (Eigen::Index k = 0; k < t4.vertices.cols(); ++k) {
      const std::string at = what + " vertex " + std::to_string(k);
      const Eigen::Matrix<double, 6, 1> q = t4.vertices.col(k);
      const Task one{"one", t4.vertices.col(k)};
      // Each gauge is the one-vertex task's (TaskRhoLp = 1 / gauge).
      ExpectOptimalBasis(pair, q, of_pair[k], at + " (pair)");
      EXPECT_LT(RelativeDifference(1.0 / of_pair[k].gauge, TaskRhoLp(pair, one)), 1e-9) << at;
      ExpectOptimalBasis(triple, q, cold[k], at + " (triple, cold)");
      EXPECT_LT(RelativeDifference(1.0 / cold[k].gauge, TaskRhoLp(triple, one)), 1e-9) << at;
      // More columns: a gauge no larger (the pair's basis is primal feasible).
      EXPECT_LE(cold[k].gauge, of_pair[k].gauge * (1.0 + 1e-12)) << at;
      starts[k] = of_pair[k];  // the pair's columns come first in the triple: same indices
      started += of_pair[k].optimal;
      // Not a basis (one contact's wrenches) or a wrong inverse: both fall back.
      bad[k] = of_pair[k];
      if (k % 2 == 0) {
        bad[k].basis = {{0, 1, 2, 3, 4, 5}};
      } else {
        bad[k].inverse *= 2.0;
      }
    }
    for (const auto* s : {&starts, &bad}) {
      const std::vector<VertexGauge> warm = SolveVertexGauges(triple, t4.vertices, *s);
      for (Eigen::Index k = 0; k < t4.vertices.cols(); ++k) {
        const std::string at =
            what + " vertex " + std::to_string(k) + (s == &bad ? " (bad start)" : " (started)");
        ExpectOptimalBasis(triple, t4.vertices.col(k), warm[k], at);
        EXPECT_LT(RelativeDifference(warm[k].gauge, cold[k].gauge), 1e-9) << at;
      }
    }
  }
  EXPECT_EQ(started, 4 * 16);
  // Fewer than 6 wrenches: no LP.
  const std::vector<VertexGauge> none =
      SolveVertexGauges(WrenchMatrix::Identity(6, 5), t4.vertices, {});
  for (const VertexGauge& g : none) EXPECT_FALSE(g.optimal);
}

}  // namespace
}  // namespace qdistance_test
}  // namespace cograsp
