#pragma once
// The particles' contacts with the container: analytic walls (box compartments, cylinder), evaluated
// lanes::kLanes contacts at a time with the pairs' group evaluator (engine/contact/ContactForces.h), and mesh
// walls, one contact at a time with the same laws; the walls' contact histories and per-sphere constants.
// Walls have infinite radius and mass: a contact's R* is the sphere's radius and m* its mass (as LIGGGHTS'
// mesh walls).
#include "engine/collision/ContainerWalls.h"
#include "engine/contact/ContactHistory.h"
#include "engine/particles/PairTable.h"
#include "engine/particles/ParticleSet.h"
#include "engine/system/DemSettings.h"
#include "engine/system/ForceSums.h"
#include "engine/system/StepGuards.h"
#include "geometry/SphereTriangleContact.h"
#include "geometry/TriangleMesh.h"

#include <memory>
#include <vector>

namespace pdamp {

class MeshWallQuery;

// Where the container is and how fast it moves at one force evaluation (lab frame).
struct WallPose {
  Vec3 origin, velocity;
};

class WallForces {
public:
  static constexpr int kMaxWalls = ContainerWalls::kMaxAnalyticWalls;
  // The history of a touching mesh feature.
  struct MeshHistory {
    int key;
    ContactHistory h;
  };

  // Particles of a compartmented box belong to the compartment they start in (container at startOrigin).
  // uniformSpheres: one kind of sphere (PairForces::uniformSpheres), whose constants the lanes splat.
  WallForces(ParticleSet& particles, const PairTable& table, const ContainerWalls& walls,
             const DemSettings& settings, const StepGuards& guards, bool uniformSpheres,
             const Vec3& startOrigin);
  ~WallForces();
  WallForces(const WallForces&) = delete;
  WallForces& operator=(const WallForces&) = delete;

  // Analytic walls: the contacts of particles [begin, end), in particle and then wall order.
  template <NormalLaw N, FrictionModel F>
  void analytic(double t, std::size_t begin, std::size_t end, const WallPose& pose, ContactSums& sums);
  // Mesh walls: every particle's contacts, one per wall feature. step: for the escape message.
  template <NormalLaw N, FrictionModel F>
  void mesh(double t, long step, const WallPose& pose, ContactSums& sums);

  // Adds each particle's wall contacts to z; then sets the walls' caps from the counts z (DampingCaps.h).
  void countContacts(std::vector<int>& z) const;
  void scaleCaps(const std::vector<int>& z, double dt);

  // Overlap of particle i with analytic wall w of its box compartment, container at origin.
  double boxOverlap(int i, int w, const Vec3& origin) const;
  long meshQueries() const;

  // For the energy state: a particle's constants, its analytic walls' overlaps (how many walls) and
  // histories, and its mesh contacts now (in key order) and histories (sorted by key).
  const NormalLawCoefficients& law(std::size_t i) const { return law_[i]; }
  double ktCoeff(std::size_t i) const { return kt_[i]; }
  int analyticOverlaps(std::size_t i, const Vec3& pos, double (&out)[kMaxWalls]) const;
  const ContactHistory& analyticHistory(std::size_t i, int w) const {
    return wallContacts_[i * kMaxWalls + static_cast<std::size_t>(w)];
  }
  std::vector<MeshContact> meshContactsAt(const Vec3& pos, double r) const;
  const std::vector<MeshHistory>& meshHistory(std::size_t i) const { return meshHistory_[i]; }

private:
  struct Group; // up to lanes::kLanes analytic-wall contacts (WallForces.cpp)
  template <NormalLaw N, FrictionModel F, class Walls>
  void analyticKind(Walls walls, double t, std::size_t begin, std::size_t end, const WallPose& pose,
                    ContactSums& sums);
  template <NormalLaw N, FrictionModel F>
  void group(Group& g, double t, const WallPose& pose, ContactSums& sums);
  // One particle-wall contact: normal force and friction on particle i (lab frame), history updated. Used by
  // the mesh walls, whose contacts are matched to their feature histories one particle at a time (one or two
  // contacts, no group of lanes to fill).
  template <NormalLaw N, FrictionModel F>
  [[gnu::always_inline]] void contact(std::size_t i, ContactHistory& c, const Vec3& nrm, double overlap,
                                      const Vec3& vWall, double t, int wall, ContactSums& sums);

  ParticleSet& particles_;
  const PairTable& table_;
  const ContainerWalls& walls_;
  const DemSettings& settings_;
  const StepGuards& guards_;
  FrictionConstants friction_;
  bool uniformSpheres_;
  std::vector<unsigned char> wallMask_;      // analytic walls, per particle: bit w set while touching wall w
  std::vector<ContactHistory> wallContacts_; // analytic walls: kMaxWalls per particle
  std::vector<int> compartment_;             // compartmented box: each particle's box
  // Mesh walls: candidate triangles per particle, and the history of each touching feature (sorted by key).
  std::unique_ptr<MeshWallQuery> meshQuery_;
  std::vector<std::vector<MeshHistory>> meshHistory_;
  std::vector<MeshHistory> meshNext_;
  std::vector<MeshContact> meshContacts_;
  Aabb escapeBounds_; // mesh walls: a centre outside these has left the container
  // Per particle: the law's constants against a wall, and the caps as PairForces::Contact's.
  std::vector<NormalLawCoefficients> law_;
  std::vector<double> kt_, mt_;
  std::vector<double> maxDamping_, frictionCap_;
};

} // namespace pdamp
