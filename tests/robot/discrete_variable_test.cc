// The NDEBUG trap (notes/dependencies.md): Debian's Simbody is built without NDEBUG and
// SimTK::CacheEntryInfo changes layout with it, so code compiled with -DNDEBUG that includes
// Simbody crashes once a Force allocates a discrete state variable. This file is compiled through
// rpd_simbody_sources (-UNDEBUG) in whatever build type the tree uses (Release in CI): it must run.
#include <Simbody.h>

#include <gtest/gtest.h>

namespace {

class HoldingForce : public SimTK::Force::Custom::Implementation {
 public:
  HoldingForce(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& body)
      : forces_(forces), body_(body) {}
  void realizeTopology(SimTK::State& state) const override {
    index_ = forces_.allocateDiscreteVariable(state, SimTK::Stage::Dynamics,
                                              new SimTK::Value<SimTK::Real>(0.5));
  }
  SimTK::DiscreteVariableIndex index() const { return index_; }
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const override {
    const SimTK::Real q_sp =
        SimTK::Value<SimTK::Real>::downcast(forces_.getDiscreteVariable(state, index_)).get();
    const SimTK::Real q = body_.getOneQ(state, SimTK::MobilizerQIndex(0));
    const SimTK::Real u = body_.getOneU(state, SimTK::MobilizerUIndex(0));
    body_.applyOneMobilityForce(state, SimTK::MobilizerUIndex(0), 50.0 * (q_sp - q) - 5.0 * u,
                                mobility_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  const SimTK::GeneralForceSubsystem& forces_;
  SimTK::MobilizedBody body_;
  mutable SimTK::DiscreteVariableIndex index_;
};

TEST(RobotDiscreteVariableTest, ForceWithDiscreteVariableRunsInThisBuildType) {
#ifdef NDEBUG
  FAIL() << "this translation unit must be compiled without NDEBUG";
#endif
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::MobilizedBody::Pin pin(
      matter.Ground(), SimTK::Transform(),
      SimTK::Body::Rigid(SimTK::MassProperties(1.0, SimTK::Vec3(0.1, 0, 0), SimTK::Inertia(0.02))),
      SimTK::Transform());
  auto* impl = new HoldingForce(forces, pin);
  SimTK::Force::Custom(forces, impl);
  SimTK::State state = system.realizeTopology();
  SimTK::RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(1e-8);
  integ.initialize(state);
  // the first call after (re)initialization only reports the start of a continuous interval
  while (integ.getTime() < 2.0) integ.stepTo(2.0, 2.0);
  EXPECT_NEAR(pin.getOneQ(integ.getState(), SimTK::MobilizerQIndex(0)), 0.5, 1e-3);
  // change the set-point in the state: the servo follows
  SimTK::Value<SimTK::Real>::updDowncast(
      forces.updDiscreteVariable(integ.updAdvancedState(), impl->index()))
      .upd() = -0.25;
  integ.reinitialize(SimTK::Stage::Dynamics, false);
  while (integ.getTime() < 4.0) integ.stepTo(4.0, 4.0);
  EXPECT_NEAR(pin.getOneQ(integ.getState(), SimTK::MobilizerQIndex(0)), -0.25, 1e-3);
}

}  // namespace
