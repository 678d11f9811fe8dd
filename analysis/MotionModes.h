#pragma once
// Motion-mode classifier (paper Sect. 2.1, Fig. 1): from snapshots of the bed taken at the container's x = 0
// crossings, tells solid-like, local fluidization, global fluidization, bouncing bed and decoupled apart, or
// reports a transition with its two nearest modes. Pure analysis: it never steps a simulation.
// The criteria, their thresholds and the physical reason for each are in docs/motion-modes.md.
#include "core/Vec3.h"

#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace pdamp {

// Which x = 0 crossing a snapshot was taken at: container velocity +V d or -V d.
enum class Crossing { PlusV, MinusV };

// Optional contact statistics of one snapshot; reported, never used by the criteria.
struct ModeContactStats {
  int particleContacts = 0;   // touching particle-particle pairs
  int wallContacts = 0;       // touching particle-wall pairs
  double meanWallForce = 0.0; // mean magnitude of the wall contact forces [N]
};

// The bed at one x = 0 crossing. Every vector is expressed in the container's axes; positions and relative
// velocities are in the container frame (origin at the box centre, velocity relative to the container).
struct ModeSnapshot {
  double time = 0.0; // [s], for the record only
  Crossing crossing = Crossing::PlusV;
  Vec3 containerVelocity = Vec3::Zero(); // [m/s]; must point along +d (PlusV) or -d (MinusV)
  std::vector<Vec3> position;            // [m]
  std::vector<Vec3> relativeVelocity;    // v - v_container [m/s]
  std::vector<Vec3> absoluteVelocity;    // lab velocity [m/s]; empty: relativeVelocity + containerVelocity
  std::optional<ModeContactStats> contacts;
};

// What stays the same over the snapshots.
struct ModeBed {
  Vec3 halfExtents = Vec3::Zero();          // inner half edge lengths of the box (or the cavity's bounds) [m]
  Vec3 centre = Vec3::Zero();               // centre of that box in the snapshots' frame [m]
  std::vector<double> radius;               // per particle [m]; mass is taken as proportional to r^3
  Vec3 excitationDirection = Vec3(1, 0, 0); // d, unit, container axes
  Vec3 gravityDirection = Vec3(0, 0, -1);   // unit, or zero for zero gravity, container axes
  // h: the free travel of the packed bed along d, kappa L of paper Eq. (21) [m]; 0 if unknown (then only the
  // clearance at the crossings can show a bouncing bed).
  double freeTravel = 0.0;
};

// The thresholds (all speeds in units of the speed amplitude V). Defaults and reasons: docs/motion-modes.md.
struct MotionModeCriteria {
  double layerThickness = 1.0;  // slab thickness along the height, in mean particle diameters
  int minLayerPopulation = 4;   // a slab with fewer particles per snapshot joins the slab below
  double stillSpeed = 0.1;      // a layer moves with the container if its RMS |v_rel| / V is at most this
  double irregularSpread = 0.2; // a layer is fluidized if its irregular spread / V is at least this
  double shuttleMin = 0.5;      // bouncing bed: |shuttle| at least this
  double shuttleMax = 0.25;     // every other mode: |shuttle| at most this
  double minClearance = 0.1;    // bouncing bed: free travel along d at least this many mean diameters
  double bodySpread = 0.4; // the centre-of-mass swing counts for a bed whose layers' spread is below this
  double decoupledCounter = 0.7; // decoupled: counterMotion at least this ...
  double decoupledSpeed = 0.5;   // ... and RMS |v_abs| / V at most this
  double coupledCounter = 0.5;   // solid-like and fluidized: counterMotion at most this ...
  double coupledSpeed = 0.7;     // ... or RMS |v_abs| / V at least this
};

struct MotionModeResult {
  enum class MotionMode {
    SolidLike,
    LocalFluidization,
    GlobalFluidization,
    BouncingBed,
    Decoupled,
    Transition
  };

  // One slab of the bed along the height, pooled over the snapshots (index 0 at the bottom).
  struct Layer {
    double height = 0.0;     // mean centre height above the lowest centre, in mean diameters
    double population = 0.0; // particles per snapshot
    double relSpeed = 0.0;   // RMS |v_rel| / V
    double spread = 0.0;     // RMS |v_rel - layer mean| / V: the irregular part
    double coherence = 1.0;  // 1 - spread^2 / relSpeed^2: share of the relative motion that is common
  };

  MotionMode mode = MotionMode::Transition;
  // For a transition the two modes it is nearest to; otherwise nearest == mode and secondNearest is the
  // closest other mode.
  MotionMode nearest = MotionMode::Transition;
  MotionMode secondNearest = MotionMode::Transition;
  std::map<std::string, double> metrics; // names and meanings: docs/motion-modes.md
  std::vector<Layer> layers;
  std::string reason; // one line: the verdict and the metrics that decided it

  // The named metric; throws InputError if there is no such metric.
  double metric(const std::string& name) const;
};

using MotionMode = MotionModeResult::MotionMode;

// "solid-like", "local-fluidization", "global-fluidization", "bouncing-bed", "decoupled", "transition".
std::string toString(MotionMode mode);

// Classifies the motion over the measured window. speedAmplitude is V = X Omega [m/s]. Throws InputError for
// no snapshots, no particles, mismatched array sizes, non-positive V, radii or half extents, a non-unit
// excitation direction, a gravity direction that is neither unit nor zero, a crossing label that
// disagrees with the sign of containerVelocity . d, or criteria whose mode regions would overlap.
MotionModeResult classifyMotionMode(std::span<const ModeSnapshot> snapshots, const ModeBed& bed,
                                    double speedAmplitude, const MotionModeCriteria& criteria = {});

} // namespace pdamp
