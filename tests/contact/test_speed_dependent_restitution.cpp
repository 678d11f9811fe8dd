// The dbar lookup table and the speed-dependent restitution models.
#include "engine/contact/DbarSolver.h"
#include "engine/contact/DbarTable.h"
#include "engine/contact/SpeedDependentRestitution.h"
#include "core/Errors.h"
#include "engine/particles/MaterialLibrary.h"
#include "engine/system/BinaryImpact.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pdamp {
namespace {

TEST(DbarTable, DeliversRequestedRestitution) {
  // The restitution the interpolated factor really produces, from the exact relation.
  double worst = 0.0;
  // Below e = 0.1 dbar is 1 to four digits and inverting the relation is ill-conditioned.
  for (double e = 0.1; e <= 0.999; e += 0.000377) {
    const double dbar = DbarTable::instance().factor(e) * e;
    worst = std::max(worst, std::abs(restitutionFromDbar(dbar) - e));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(TableRestitution, InterpolatesInLogSpeedAndClampsAtTheEnds) {
  const TableRestitution t({0.01, 1.0}, {0.9, 0.5}, "test");
  EXPECT_NEAR(t.restitution(0.1), 0.7, 1e-12); // halfway in log v
  EXPECT_NEAR(t.restitution(1e-4), 0.9, 1e-12);
  EXPECT_NEAR(t.restitution(10.0), 0.5, 1e-12);
  EXPECT_NEAR(t.gonthierFactor(0.1), solveDbar(0.7) / 0.7, 1e-6);
}

TEST(TableRestitution, RejectsBadTables) {
  EXPECT_THROW(TableRestitution({0.1}, {0.9}, "t"), InputError);
  EXPECT_THROW(TableRestitution({0.1, 0.05}, {0.9, 0.8}, "t"), InputError);
  EXPECT_THROW(TableRestitution({0.1, 0.2}, {0.9, 1.3}, "t"), InputError);
}

TEST(TableRestitution, BinaryImpactReboundsWithTheTablesValue) {
  // Each impact takes e at its own approach speed: the DEM must reproduce the table at the table's speeds.
  // At the automatic time step (t_c / max(20, 23 dbar/e)) Gear5's restitution error stays below 2e-3: 1.6e-3
  // at e = 0.6, where 23 dbar/e = 22.4 steps per contact is the coarsest relative to the damping; that is
  // 0.3 % of the dissipated share 1 - e^2.
  auto table = std::make_shared<TableRestitution>(std::vector<double>{0.01, 0.1, 1.0, 5.0},
                                                  std::vector<double>{0.95, 0.8, 0.6, 0.4}, "test");
  for (double v : {0.01, 0.1, 1.0, 5.0}) {
    BinaryImpactSetup s;
    s.sphere = *builtinMaterial("S235");
    s.wall = *builtinMaterial("AL6060");
    s.pair = BinaryImpactPair::SphereWall;
    s.restitution = table;
    s.speed = v;
    EXPECT_NEAR(simulateBinaryImpact(s).restitution, table->restitution(v), 2e-3) << "v = " << v;
  }
}

} // namespace
} // namespace pdamp
