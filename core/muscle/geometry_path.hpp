#pragma once
// Muscle–tendon paths with OpenSim's semantics: the length is the sum of the straight segments
// between consecutive *active* path points. A ConditionalPathPoint is active while its
// coordinate lies in its range; a MovingPathPoint's location in its body is a function of
// coordinates. Templated on the scalar so that moment arms are derivatives of the traced
// length: activity is a 0/1 select (select_less), so a graph stays valid when a point switches.

#include <string>
#include <vector>

#include "core/common/select.hpp"
#include "core/common/spline.hpp"
#include "core/dynamics/inverse_dynamics.hpp"
#include "core/muscle/degroote2016.hpp"

namespace gaitopt {

/// A function of one coordinate: constant, linear or OpenSim SimmSpline, times a scale.
struct CoordinateFunction {
  enum class Kind { kConstant, kLinear, kSpline };
  Kind kind = Kind::kConstant;
  int coordinate = -1;
  double constant = 0, slope = 0, intercept = 0, scale = 1;
  SimmSpline spline;

  template <class S>
  S operator()(const std::vector<S>& c) const {
    switch (kind) {
      case Kind::kConstant:
        return S(scale * constant);
      case Kind::kLinear:
        return S(scale) * (S(slope) * c[coordinate] + S(intercept));
      case Kind::kSpline:
        return S(scale) * spline(c[coordinate]);
    }
    return S(0.0);
  }
};

struct PathPoint {
  enum class Kind { kFixed, kConditional, kMoving };
  Kind kind = Kind::kFixed;
  std::string name;
  int body = -1;                 ///< -1 = ground
  Vec3<double> location{0, 0, 0};  ///< in the body frame (fixed and conditional points)
  int coordinate = -1;           ///< conditional: the coordinate that switches it
  double range_min = 0, range_max = 0;
  CoordinateFunction moving[3];  ///< moving: x, y, z in the body frame
};

struct Muscle {
  std::string name, type;  ///< e.g. "soleus_r", "DeGrooteFregly2016Muscle"
  MuscleParameters parameters;
  std::vector<PathPoint> path;
};

/// 1 when the point is on the path at these coordinates, else 0.
template <class S>
S path_point_activity(const PathPoint& p, const std::vector<S>& c) {
  if (p.kind != PathPoint::Kind::kConditional) return S(1.0);
  const S& q = c[p.coordinate];
  return select_less(q, S(p.range_min), S(0.0), select_less(S(p.range_max), q, S(0.0), S(1.0)));
}

/// Muscle–tendon length [m] for the values of all coordinates (locked ones at their value).
/// Segment (i, j) counts when i and j are active and every point between them is not; the
/// pairs are limited to those with only conditional points in between.
template <class S>
S muscle_tendon_length(const MultibodyModel& m, const Muscle& muscle, const std::vector<S>& c) {
  using std::sqrt;
  std::vector<Mat3<S>> R_GB;
  std::vector<Vec3<S>> p_GB;
  body_poses(m, c, R_GB, p_GB);
  const int n = static_cast<int>(muscle.path.size());
  std::vector<Vec3<S>> p_G(n);
  std::vector<S> active(n);
  for (int i = 0; i < n; ++i) {
    const PathPoint& pp = muscle.path[i];
    Vec3<S> local{S(pp.location.x), S(pp.location.y), S(pp.location.z)};
    if (pp.kind == PathPoint::Kind::kMoving) {
      local = {pp.moving[0](c), pp.moving[1](c), pp.moving[2](c)};
    }
    p_G[i] = pp.body < 0 ? local : p_GB[pp.body] + R_GB[pp.body] * local;
    active[i] = path_point_activity(pp, c);
  }
  S length(0.0);
  for (int i = 0; i < n; ++i) {
    S skipped(1.0);  // Π (1 − α_k) over the points between i and j
    for (int j = i + 1; j < n; ++j) {
      const Vec3<S> d = p_G[j] - p_G[i];
      length += active[i] * active[j] * skipped * sqrt(dot(d, d));
      if (muscle.path[j].kind != PathPoint::Kind::kConditional) break;
      skipped = skipped * (S(1.0) - active[j]);
    }
  }
  return length;
}

}  // namespace gaitopt
