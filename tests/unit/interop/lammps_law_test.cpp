#include "interop/lammps_law.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/scene_error.h"
#include "model/contact_law.h"

namespace debrisbox {
namespace {

InteractionClass restitution_class(double e) {
  InteractionClass c;
  c.kn = 1e6;
  c.ks = 4e5;
  c.mu = 0.5;
  c.damping = InteractionClass::Damping::restitution;
  c.restitution = e;
  return c;
}

TEST(LammpsLaw, TsujiInversionMeetsTwoZetaAcrossTheRestitutions) {
  for (double e : {0.01, 0.05, 0.08, 0.3, 0.5, 0.9, 0.999}) {
    const LammpsLaw l = lammps_law(restitution_class(e), "s.json", "/contact/particle_particle");
    EXPECT_TRUE(l.tsuji);
    EXPECT_NEAR(tsuji_alpha(l.damping), 2.0 * damping_ratio_from_restitution(e), 1e-13) << e;
    EXPECT_DOUBLE_EQ(l.xgammat, std::sqrt(0.4));
  }
  EXPECT_LT(lammps_law(restitution_class(0.05), "s.json", "/c").damping, 0.0);
}

TEST(LammpsLaw, DashpotsAreDampingVelocityWithTheirRatio) {
  InteractionClass c;
  c.kn = 1e6;
  c.ks = 5e5;
  c.mu = 0.4;
  c.eta_n = 200;
  c.eta_s = 50;
  const LammpsLaw l = lammps_law(c, "s.json", "/contact/particle_particle");
  EXPECT_FALSE(l.tsuji);
  EXPECT_EQ(lammps_law_words(l),
            "hooke 1000000 200 tangential linear_history 500000 0.25 0.40000000000000002 damping velocity limit_damping");
  c.ks = 0.0;
  EXPECT_NE(lammps_law_words(lammps_law(c, "s.json", "/c")).find("linear_nohistory 0.25"), std::string::npos);
}

TEST(LammpsLaw, RefusalsNameTheKey) {
  InteractionClass c = restitution_class(0.5);
  c.rolling_resistance = 0.1;
  try {
    lammps_law(c, "s.json", "/contact/pairs/1");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.json_path(), "/contact/pairs/1/rolling_resistance");
  }
  EXPECT_THROW(lammps_law(restitution_class(0.9999), "s.json", "/c"), SceneError);
  EXPECT_FALSE(lammps_law(restitution_class(1.0), "s.json", "/c").tsuji);  // no dashpot at all
}

}  // namespace
}  // namespace debrisbox
