#include "planner/preformed_grasp.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

namespace graspsim {
namespace {

std::string name(HandPart part) { return std::string(to_string(part)); }

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// A lateral offset may use this fraction of the room between the axis and the surface, so that fingers side by
// side stay on the object and, on round objects, within about 49 degrees of the pinch axis.
constexpr double kMaxOffsetFraction = 0.75;
constexpr double kDeg = kPi / 180.0;

std::string metres(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value << " m";
  return out.str();
}

// Horizontal distance from the axis to the surface at depth d: the smallest over directions (box: the nearer
// side face) and the largest.
double room_min(const Primitive& p, double depth) {
  const double z = top_height(p) - depth;
  switch (p.kind) {
    case PrimitiveKind::box: return std::min(p.half_extents.x(), p.half_extents.y());
    case PrimitiveKind::sphere: return std::sqrt(std::max(0.0, p.radius * p.radius - z * z));
    case PrimitiveKind::cylinder: return p.radius;
    case PrimitiveKind::cone: return p.radius * std::clamp(depth / p.height, 0.0, 1.0);
  }
  return 0.0;
}
double room_max(const Primitive& p, double depth) {
  if (p.kind == PrimitiveKind::box) return std::max(p.half_extents.x(), p.half_extents.y());
  return room_min(p, depth);
}

// The smallest horizontal half-width over a depth range (the extremes are at its ends or, for a sphere, there).
double narrowest(const Primitive& p, double lo, double hi) { return std::min(room_min(p, lo), room_min(p, hi)); }
double widest(const Primitive& p, double lo, double hi) {
  double w = std::max(room_max(p, lo), room_max(p, hi));
  if (p.kind == PrimitiveKind::sphere && lo <= p.radius && p.radius <= hi) w = p.radius;
  return w;
}

// Depth range of the patterns made with the hand above the top (pinch, spherical, thumb-supported pinch):
// away from the top and bottom edges, no deeper than the fingers reach; a sphere within about 30 degrees of its
// equator.
struct DepthRange {
  double lo, hi;
};
// Why the hand cannot span the primitive anywhere in the depth range (its narrowest width exceeds the aperture);
// empty when it can.
std::string wider_than_aperture(const Primitive& p, const DepthRange& d, const HandGeometry& hand) {
  const double width = 2 * narrowest(p, d.lo, d.hi);
  if (width <= hand.max_aperture) return {};
  return "narrowest width " + metres(width) + " exceeds the hand's aperture " + metres(hand.max_aperture);
}

DepthRange top_approach_depths(const PreformedGrasp& g, double min_room) {
  const Primitive& p = g.primitive;
  const HandGeometry& hand = g.hand;
  const double H = 2 * top_height(p);
  DepthRange r{0.15 * H, std::min(0.85 * H, hand.finger_length)};
  if (p.kind == PrimitiveKind::sphere) r = {0.5 * p.radius, std::min(1.5 * p.radius, hand.finger_length)};
  if (p.kind == PrimitiveKind::cone) r.lo = std::max(r.lo, p.height * min_room / p.radius);
  // No deeper than the fingertips reach on the real object; on a tall object the prints start within half of it.
  if (g.max_depth < r.hi) {
    r.hi = g.max_depth;
    r.lo = std::min(r.lo, 0.5 * g.max_depth);
  }
  return r;
}

ParameterRange angle_range() { return {"angle", 0.0, kTwoPi, 0.15, true}; }
ParameterRange length_range(std::string name, double lo, double hi, double step_fraction = 0.1) {
  return {std::move(name), lo, hi, std::max(step_fraction * (hi - lo), 1e-4), false};
}

void make_pinch(PreformedGrasp& g) {
  const Primitive& p = g.primitive;
  const HandGeometry& hand = g.hand;
  const double tip = hand.fingertip_width;
  // Two fingers side by side need a lateral half-room of tip / 2 / kMaxOffsetFraction.
  const DepthRange d = top_approach_depths(g, tip / 2 / kMaxOffsetFraction);
  if (d.lo > d.hi) {
    g.unfit_reason = "no depth between " + metres(d.lo) + " and " + metres(d.hi) +
                     " from the top leaves room for the fingers within their reach";
    return;
  }
  g.unfit_reason = wider_than_aperture(p, d, hand);
  if (!g.unfit_reason.empty()) return;
  const double s_hi = std::min(hand.finger_spacing, 2 * kMaxOffsetFraction * widest(p, d.lo, d.hi));
  if (s_hi < tip) {
    g.unfit_reason = "too narrow for F1 and F2 side by side: the widest lateral room allows a spacing of " +
                     metres(s_hi) + ", two fingertips need " + metres(tip);
    return;
  }
  g.parameters = {angle_range(), length_range("depth", d.lo, d.hi), length_range("spacing", tip, s_hi, 0.15)};
}

void make_spherical(PreformedGrasp& g) {
  const Primitive& p = g.primitive;
  const HandGeometry& hand = g.hand;
  const double r_min = hand.fingertip_width / std::sqrt(3.0);  // three fingertips 120 deg apart, tip widths apart
  DepthRange d = top_approach_depths(g, r_min);
  if (p.kind == PrimitiveKind::cone) d.hi = std::min(d.hi, p.height * (hand.max_aperture / 2) / p.radius);
  if (d.lo > d.hi) {
    g.unfit_reason = "no depth between " + metres(d.lo) + " and " + metres(d.hi) +
                     " from the top gives a grasp circle the three fingertips fit around";
    return;
  }
  if (widest(p, d.lo, d.hi) < r_min) {
    g.unfit_reason = "too thin for three fingertips 120 degrees apart: radius " + metres(widest(p, d.lo, d.hi)) +
                     ", needs " + metres(r_min);
    return;
  }
  if (2 * narrowest(p, d.lo, d.hi) > hand.max_aperture) {
    g.unfit_reason = "grasp circle diameter " + metres(2 * narrowest(p, d.lo, d.hi)) +
                     " exceeds the hand's aperture " + metres(hand.max_aperture);
    return;
  }
  g.parameters = {angle_range(), length_range("depth", d.lo, d.hi)};
}

void make_thumb_supported(PreformedGrasp& g) {
  const Primitive& p = g.primitive;
  const HandGeometry& hand = g.hand;
  const double r_min = hand.fingertip_width / std::sqrt(3.0);
  const DepthRange d = top_approach_depths(g, r_min);
  if (d.lo > d.hi) {
    g.unfit_reason = "no depth between " + metres(d.lo) + " and " + metres(d.hi) +
                     " from the top leaves room for three fingers within their reach";
    return;
  }
  g.unfit_reason = wider_than_aperture(p, d, hand);
  if (!g.unfit_reason.empty()) return;
  if (widest(p, d.lo, d.hi) < r_min) {
    g.unfit_reason = "too thin for three fingertips around it: half-width " + metres(widest(p, d.lo, d.hi)) +
                     ", needs " + metres(r_min);
    return;
  }
  g.parameters = {angle_range(), length_range("depth", d.lo, d.hi)};
}

double reach(const HandGeometry& hand) { return hand.finger_length + hand.palm_width / 2; }

void make_palm_supported(PreformedGrasp& g) {
  const Primitive& p = g.primitive;
  const HandGeometry& hand = g.hand;
  const double tip = hand.fingertip_width;
  const double H = 2 * top_height(p);
  if (p.kind == PrimitiveKind::cone) {
    // Near the wide base (the flask held low, thumb under it), where F1 and F2 fit side by side at every depth.
    const DepthRange d{std::max(0.5 * H, p.height * (tip / 2 / kMaxOffsetFraction) / p.radius), 0.85 * H};
    if (d.lo > d.hi) {
      g.unfit_reason = "too slender for F1 and F2 side by side on its side near the base";
      return;
    }
    if (2 * room_min(p, d.lo) > hand.max_aperture) {
      g.unfit_reason = "width " + metres(2 * room_min(p, d.lo)) + " exceeds the hand's aperture " +
                       metres(hand.max_aperture);
      return;
    }
    const double s_hi = std::min(hand.finger_spacing, 2 * kMaxOffsetFraction * room_min(p, d.lo));
    g.parameters = {angle_range(), length_range("depth", d.lo, d.hi), length_range("spacing", tip, s_hi, 0.15),
                    length_range("thumb_offset", 0.0, 0.7 * p.radius)};
    return;
  }
  const double s_hi = std::min(hand.finger_spacing, 0.6 * H);
  if (s_hi < tip) {
    g.unfit_reason = "too short along its axis (" + metres(H) + ") for F1 and F2 side by side";
    return;
  }
  const DepthRange d{0.1 * H + s_hi / 2, 0.9 * H - s_hi / 2};
  g.unfit_reason = wider_than_aperture(p, d, hand);
  if (!g.unfit_reason.empty()) return;
  // The fingers wrap from the palm round to angle 180 deg +- wrap: an arc of rho (pi - wrap) they must reach.
  const double rho = widest(p, d.lo, d.hi);
  const double wrap_hi = 80 * kDeg;
  const double wrap_lo = std::max(20 * kDeg, kPi - reach(hand) / rho);
  if (wrap_lo > wrap_hi) {
    g.unfit_reason = "too large (half-width " + metres(rho) + ") for the fingers to wrap around";
    return;
  }
  g.parameters = {angle_range(), length_range("depth", d.lo, d.hi), length_range("spacing", tip, s_hi, 0.15),
                  {"wrap", wrap_lo, wrap_hi, 0.1, false}};
}

// Lays finger-prints in the primitive's local frame and maps them to the object frame.
class Layout {
 public:
  explicit Layout(const PreformedGrasp& g) : g_(g), local_(g.primitive), top_(top_height(g.primitive)) {
    local_.pose = Eigen::Isometry3d::Identity();
  }

  double z_at(double depth) const { return top_ - depth; }

  // Distance from the axis point at height z to the surface along the horizontal direction dir; 0 if outside.
  double room(double z, const Vector3d& dir) const {
    const Vector3d start(0, 0, z);
    if (!contains(local_, start)) return 0.0;
    const auto hit = intersect(local_, Ray{start, dir, std::numeric_limits<double>::infinity()});
    return hit ? hit->distance : 0.0;
  }

  // Side print in direction angle at height z, offset laterally; false (with a reason) when it falls off.
  bool side(HandPart part, double z, double angle, double offset) {
    const Vector3d u(std::cos(angle), std::sin(angle), 0.0);
    const Vector3d t(-std::sin(angle), std::cos(angle), 0.0);
    if (offset != 0.0 && std::abs(offset) > kMaxOffsetFraction * room(z, offset > 0 ? t : Vector3d(-t))) {
      fail(name(part) + " would fall off the object's side (lateral offset too large here)");
      return false;
    }
    const Vector3d start = Vector3d(0, 0, z) + offset * t;
    if (!contains(local_, start)) {
      fail(name(part) + " lies above or below the object");
      return false;
    }
    const auto hit = intersect(local_, Ray{start, u, std::numeric_limits<double>::infinity()});
    if (!hit) {
      fail(name(part) + ": no side surface in its direction");
      return false;
    }
    const Vector3d axis_point(0, 0, hit->point.z());
    Vector3d inward = axis_point - hit->point;
    if (inward.norm() < 1e-12) inward = -hit->normal;
    add(part, hit->point, inward.normalized());
    return true;
  }

  // Print on a cap (the cone's base), pushing along the axis.
  void cap(HandPart part, const Vector3d& point, const Vector3d& push) { add(part, point, push); }

  void fail(std::string why) {
    if (out_.invalid_reason.empty()) out_.invalid_reason = std::move(why);
  }

  // Widest distance between thumb, F1 and F2 within the aperture; palm-supported: fingers within reach of the palm.
  void check_hand(bool palm) {
    if (!out_.valid()) return;
    double widest_pair = 0.0;
    for (std::size_t i = 0; i < out_.prints.size(); ++i)
      for (std::size_t j = i + 1; j < out_.prints.size(); ++j)
        if (out_.prints[i].part != HandPart::palm && out_.prints[j].part != HandPart::palm)
          widest_pair = std::max(widest_pair, (out_.prints[i].point - out_.prints[j].point).norm());
    if (widest_pair > g_.hand.max_aperture) {
      fail("fingers wider apart than the hand opens (" + metres(g_.hand.max_aperture) + ")");
      return;
    }
    if (!palm) return;
    Vector3d palm_centre = Vector3d::Zero();
    int count = 0;
    for (const FingerPrint& f : out_.prints)
      if (f.part == HandPart::palm) palm_centre += f.point, ++count;
    palm_centre /= std::max(count, 1);
    for (const FingerPrint& f : out_.prints)
      if (f.part != HandPart::palm && (f.point - palm_centre).norm() > reach(g_.hand))
        fail(name(f.part) + " is out of the fingers' reach from the palm");
  }

  // Palm prints in direction angle around height z: where a flat palm pressed against that side touches it.
  // A box's face: a patch, its 4 corners (axial +-a, lateral +-b). A cylinder's or a cone's side: the straight
  // line along it (axial +-a): prints beside it would have normals turned away from the palm's, and be points a
  // flat palm cannot reach. A sphere: the one point a palm facing it horizontally touches, on its equator.
  void palm(double z, double angle, double a) {
    const PrimitiveKind kind = g_.primitive.kind;
    if (kind == PrimitiveKind::sphere) {
      side(HandPart::palm, 0.0, angle, 0.0);
      return;
    }
    const Vector3d t(-std::sin(angle), std::cos(angle), 0.0);
    const double b = kind == PrimitiveKind::box ? std::min(g_.hand.palm_width / 4, 0.3 * std::min(room(z, t), room(z, -t)))
                                                : 0.0;
    const std::vector<double> lateral = b > 0.0 ? std::vector<double>{-b, b} : std::vector<double>{0.0};
    for (double dz : {a, -a})
      for (double dl : lateral)
        if (!side(HandPart::palm, z + dz, angle, dl)) return;
  }

  FingerPrints take() { return std::move(out_); }

 private:
  void add(HandPart part, const Vector3d& p_P, const Vector3d& dir_P) {
    const Eigen::Isometry3d& X = g_.primitive.pose;
    out_.prints.push_back(FingerPrint{part, X * p_P, (X.linear() * dir_P).normalized()});
  }

  const PreformedGrasp& g_;
  Primitive local_;
  double top_;
  FingerPrints out_;
};

}  // namespace

PreformedGrasp make_preformed_grasp(GraspType type, const Primitive& virtual_primitive, const HandGeometry& hand,
                                    double max_depth) {
  PreformedGrasp g;
  g.type = type;
  g.primitive = virtual_primitive;
  g.hand = hand;
  g.max_depth = max_depth;
  if (!(max_depth > 0.0)) {
    g.unfit_reason = "no side of the object within the fingertips' reach below its top edge";
    return g;
  }
  switch (type) {
    case GraspType::pinch: make_pinch(g); break;
    case GraspType::spherical: make_spherical(g); break;
    case GraspType::thumb_supported_pinch: make_thumb_supported(g); break;
    case GraspType::palm_supported_pinch: make_palm_supported(g); break;
  }
  for (const auto& [unmade, why] : hand.cannot_make)
    if (unmade == type) g.unfit_reason = "the hand cannot make it: " + why;
  if (!g.fits()) g.parameters.clear();
  return g;
}

double top_height(const Primitive& p) {
  switch (p.kind) {
    case PrimitiveKind::box: return p.half_extents.z();
    case PrimitiveKind::sphere: return p.radius;
    case PrimitiveKind::cylinder:
    case PrimitiveKind::cone: return p.height / 2;
  }
  return 0.0;
}

HandGeometry without_edge_reach(HandGeometry hand) {
  hand.edge_reach.clear();
  hand.edge_reach_overhang.clear();
  return hand;
}

double edge_reach_at(const HandGeometry& hand, double overhang) {
  if (!(overhang > 0.0) || hand.edge_reach.empty() || !std::isfinite(hand.straight_half_width))
    return std::numeric_limits<double>::infinity();
  const auto at = std::lower_bound(hand.edge_reach_overhang.begin(), hand.edge_reach_overhang.end(), overhang);
  if (at == hand.edge_reach_overhang.end()) return 0.0;
  return hand.edge_reach[static_cast<std::size_t>(at - hand.edge_reach_overhang.begin())];
}

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double standard_normal(std::mt19937_64& rng) {
  // Box-Muller with one of the pair: u1 in (0, 1], so the logarithm is finite.
  const double u1 = 1.0 - uniform01(rng);
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

std::vector<double> sample_parameters(const PreformedGrasp& grasp, std::mt19937_64& rng) {
  std::vector<double> values;
  values.reserve(grasp.parameters.size());
  for (const ParameterRange& r : grasp.parameters) values.push_back(r.min + (r.max - r.min) * uniform01(rng));
  return values;
}

std::vector<double> perturb_parameters(const PreformedGrasp& grasp, std::span<const double> previous,
                                       std::mt19937_64& rng) {
  std::vector<double> values(previous.begin(), previous.end());
  values.resize(grasp.parameters.size(), 0.0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const ParameterRange& r = grasp.parameters[i];
    double v = values[i] + r.step * standard_normal(rng);
    const double span = r.max - r.min;
    if (r.periodic) {
      v = r.min + std::fmod(v - r.min, span);
      if (v < r.min) v += span;
    } else {
      if (v > r.max) v = 2 * r.max - v;
      if (v < r.min) v = 2 * r.min - v;
      v = std::clamp(v, r.min, r.max);
    }
    values[i] = v;
  }
  return values;
}

FingerPrints lay_finger_prints(const PreformedGrasp& grasp, std::span<const double> parameters) {
  FingerPrints bad;
  if (!grasp.fits()) {
    bad.invalid_reason = "pattern does not fit: " + grasp.unfit_reason;
    return bad;
  }
  if (parameters.size() != grasp.parameters.size()) {
    bad.invalid_reason = "expected " + std::to_string(grasp.parameters.size()) + " parameters";
    return bad;
  }
  Layout L(grasp);
  const double angle = parameters[0];
  const double z = L.z_at(parameters[1]);
  switch (grasp.type) {
    case GraspType::pinch: {
      const double half = parameters[2] / 2;
      L.side(HandPart::thumb, z, angle, 0.0) && L.side(HandPart::finger1, z, angle + kPi, half) && L.side(HandPart::finger2, z, angle + kPi, -half);
      L.check_hand(false);
      break;
    }
    case GraspType::spherical:
      L.side(HandPart::thumb, z, angle, 0.0) && L.side(HandPart::finger1, z, angle + kTwoPi / 3, 0.0) &&
          L.side(HandPart::finger2, z, angle + 2 * kTwoPi / 3, 0.0);
      L.check_hand(false);
      break;
    case GraspType::thumb_supported_pinch:
      L.side(HandPart::thumb, z, angle + kPi / 2, 0.0) && L.side(HandPart::finger1, z, angle, 0.0) && L.side(HandPart::finger2, z, angle + kPi, 0.0);
      L.check_hand(false);
      break;
    case GraspType::palm_supported_pinch: {
      const Primitive& p = grasp.primitive;
      const double H = 2 * top_height(p);
      const double half = parameters[2] / 2;
      if (p.kind == PrimitiveKind::cone) {
        const double across = angle + kPi;
        const double rho = parameters[3];
        const bool ok = L.side(HandPart::finger1, z, across, half) && L.side(HandPart::finger2, z, across, -half);
        if (ok) L.cap(HandPart::thumb, Vector3d(rho * std::cos(across), rho * std::sin(across), -p.height / 2), Vector3d::UnitZ());
        if (ok) L.palm(z, angle, std::min(grasp.hand.palm_width / 4, 0.1 * H));
      } else {
        const double wrap = parameters[3];
        const bool ok = L.side(HandPart::thumb, z, angle + kPi - wrap, 0.0) && L.side(HandPart::finger1, z + half, angle + kPi + wrap, 0.0) &&
                        L.side(HandPart::finger2, z - half, angle + kPi + wrap, 0.0);
        if (ok) L.palm(z, angle, std::min(grasp.hand.palm_width / 4, 0.15 * H));
      }
      L.check_hand(true);
      break;
    }
  }
  FingerPrints out = L.take();
  // Thumb, F1, F2 first, then the palm, whatever order they were laid in.
  std::stable_sort(out.prints.begin(), out.prints.end(), [](const FingerPrint& a, const FingerPrint& b) {
    auto rank = [](HandPart part) {
      return part == HandPart::thumb ? 0 : part == HandPart::finger1 ? 1 : part == HandPart::finger2 ? 2 : 3;
    };
    return rank(a.part) < rank(b.part);
  });
  if (!out.valid()) out.prints.clear();
  return out;
}

}  // namespace graspsim
