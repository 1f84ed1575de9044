// Chain (thesis §6.5.3, §5.5): a kinematic chain of n joints, each a Frame J_i (its motor the joint's
// motion: a rotation, possibly with an offset) paired with a link Frame L_i (the fixed motor from joint i
// to joint i + 1; the last link reaches the end effector). Forward kinematics is the thesis's loop,
//
//     F_0 = B J_0,   F_i = F_{i−1} L_{i−1} J_i,   end = F_{n−1} L_{n−1}
//
// with the products in the order that makes every joint and link local to its parent (the thesis
// writes J_i L_{i−1} F_{i−1}, which expresses them in world axes instead).
//
// Inverse kinematics for any chain: FABRIK (Aristidou & Lasenby 2011), Jacobian-free. Joint positions
// p_0…p_n are moved tip-to-base onto the target (each p_i put on the line to p_{i+1} at its link's length:
// the meet of that line with the sphere about p_{i+1}), then base-to-tip back onto the fixed base; in
// the second pass each joint's rotor is updated by the smallest rotation, Gen::ratio(current, wanted),
// and the wanted link direction is first clamped into the joint's limit cone (at most `limit` radians from
// its rest direction in the parent frame). So every pose it returns respects the limits and has
// exactly the links' lengths. A target beyond reach gives the straightened chain pointing at it.
//
//     versor::sim::Chain<> arm(3);
//     for (int i = 0; i < 3; ++i) arm.link(i).pos(Vec(1, 0, 0));   // three unit links along x
//     auto r = arm.solve(Vec(1.5, 1.2, 0.3));                       // r.reached, r.residual
//     Vec tip = arm.end();                                          // ≈ the target
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "versor/ga/ga.hpp"
#include "versor/geo/gen.hpp"
#include "versor/sim/detail/geometry.hpp"
#include "versor/sim/frame.hpp"

namespace versor::sim {

// The answer of an inverse-kinematics solver: whether the end effector reached the target (within the
// tolerance), how far from it the end effector is, and how many iterations were used.
template <class T>
struct IKResult {
  bool reached = false;
  T residual = T(0);
  int iterations = 0;
};

template <class T>
struct IKOptions {
  T tolerance = T(sizeof(T) < 8 ? 1e-5 : 1e-11);  // absolute distance (float: 1e-5)
  int max_iterations = 6000;                      // in all, over the restarts
  int restarts = 96;                              // after a stall (with joint limits)
};

template <class T = double>
class Chain {
 public:
  using Vec = cga_t::Vec<T>;
  using Rot = cga_t::Rot<T>;
  using Mot = cga_t::Mot<T>;

  explicit Chain(std::size_t n = 0)
      : joints_(n),
        links_(n),
        frames_(n),
        limits_(n, T(3.14159265358979323846)),
        p_(n + 1),
        q_(n + 1),
        len_(n),
        best_(n) {}

  [[nodiscard]] std::size_t size() const noexcept { return joints_.size(); }
  [[nodiscard]] Frame<T>& joint(std::size_t i) noexcept { return joints_[i]; }
  [[nodiscard]] const Frame<T>& joint(std::size_t i) const noexcept { return joints_[i]; }
  [[nodiscard]] Frame<T>& link(std::size_t i) noexcept { return links_[i]; }
  [[nodiscard]] const Frame<T>& link(std::size_t i) const noexcept { return links_[i]; }
  [[nodiscard]] Frame<T>& base() noexcept { return base_; }
  [[nodiscard]] const Frame<T>& base() const noexcept { return base_; }
  // The largest angle (radians) between joint i's link and its rest direction; π means free.
  [[nodiscard]] T& limit(std::size_t i) noexcept { return limits_[i]; }
  [[nodiscard]] T limit(std::size_t i) const noexcept { return limits_[i]; }

  // Forward kinematics: the world motor of every joint (the thesis's fk loop, see the header).
  void fk() noexcept {
    for (std::size_t i = 0; i < size(); ++i) frames_[i] = world_of(i);
  }
  // World motor of joint i (after fk()).
  [[nodiscard]] const Mot& frame(std::size_t i) const noexcept { return frames_[i]; }
  [[nodiscard]] Vec position(std::size_t i) const noexcept { return origin_of(frames_[i]); }
  // The end effector's motor and position: F_{n−1} L_{n−1} (the base for an empty chain).
  [[nodiscard]] Mot end_frame() const noexcept {
    return size() == 0 ? base_.mot() : Mot(frames_.back() * links_.back().mot());
  }
  [[nodiscard]] Vec end() const noexcept { return origin_of(end_frame()); }

  // FABRIK towards a world target (see the header). Changes only the joints' rotors; runs fk().
  IKResult<T> solve(const Vec& target, const IKOptions<T>& options = {}) noexcept {
    IKResult<T> result;
    const std::size_t n = size();
    if (n == 0) {
      result.residual = detail::length(target - base_.pos());
      result.reached = result.residual <= options.tolerance;
      return result;
    }
    fk();
    // p_i: joint positions; len_i: the fixed distance from joint i to joint i + 1 (or the end)
    for (std::size_t i = 0; i < n; ++i) p_[i] = position(i);
    p_[n] = end();
    T total = 0;
    for (std::size_t i = 0; i < n; ++i) total += len_[i] = detail::length(p_[i + 1] - p_[i]);
    const Vec root = p_[0];
    const T distance = detail::length(target - root);
    if (distance > total) {  // out of reach: straighten towards the target
      for (std::size_t i = 0; i <= n; ++i) q_[i] = target;
      backward(root);
      result.iterations = 1;
    } else {
      // FABRIK; with limits it can stall in a pose whose cones block the way, so a stalled run restarts
      // from a deterministic pseudo-random pose inside the cones, keeping the best pose found.
      T best = std::numeric_limits<T>::infinity();
      int used = 0;
      for (int attempt = 0; attempt < options.restarts + 1 && used < options.max_iterations; ++attempt) {
        if (attempt > 0) perturb(static_cast<unsigned>(attempt));
        T last = std::numeric_limits<T>::infinity();
        int stalled = 0;
        for (; used < options.max_iterations; ++used) {
          // tip to base: q_n on the target, each q_i on the line to q_{i+1} at its link's length
          q_[n] = target;
          for (std::size_t i = n; i-- > 0;) q_[i] = towards(q_[i + 1], p_[i], len_[i]);
          backward(root);  // base to tip, with the limits; p_ ← the new pose
          const T r = detail::length(p_[n] - target);
          if (r < best) {
            best = r;
            for (std::size_t i = 0; i < n; ++i) best_[i] = joints_[i].rot();
          }
          if (r <= options.tolerance) break;
          stalled = r > last * (T(1) - T(1e-4)) ? stalled + 1 : 0;  // under 0.01% progress
          last = r;
          if (stalled > 40) break;
        }
        result.iterations = used + 1;
        if (best <= options.tolerance) break;
      }
      for (std::size_t i = 0; i < n; ++i) joints_[i].rot(best_[i]);
    }
    fk();
    result.residual = detail::length(end() - target);
    const T eps = std::numeric_limits<T>::epsilon();
    result.reached = result.residual <= std::max(options.tolerance, T(64) * eps * (T(1) + total));
    return result;
  }

 private:
  // A pose inside the cones: joint i turned by up to 0.9 of its limit about a pseudo-random axis (an LCG
  // seeded by the attempt, so solves are repeatable); p_ becomes that pose.
  void perturb(unsigned seed) noexcept {
    unsigned x = 2654435761u * (seed + 1u);
    auto next = [&x]() {
      x = 1664525u * x + 1013904223u;
      return T(x >> 8) / T(1u << 24) * T(2) - T(1);  // in [−1, 1)
    };
    for (std::size_t i = 0; i < size(); ++i) {
      const Vec axis = unit(Vec(next(), next(), next()));
      const T reach = std::min(limits_[i], T(3.14159265358979323846));
      joints_[i].rot(::versor::geo::Gen::rot(axis, T(0.9) * reach * next()));
    }
    fk();
    for (std::size_t i = 0; i < size(); ++i) p_[i] = position(i);
    p_[size()] = end();
  }
  static Vec origin_of(const Mot& m) noexcept { return detail::position(cga_t::Pnt<T>(T(0), T(0), T(0), T(1), T(0)).spin(m)); }
  Mot world_of(std::size_t i) const noexcept {
    return i == 0 ? Mot(base_.mot() * joints_[0].mot()) : Mot(frames_[i - 1] * links_[i - 1].mot() * joints_[i].mot());
  }
  // The point at distance len from `from` on the line towards `to` (the line–sphere meet).
  static Vec towards(const Vec& from, const Vec& to, T len) noexcept {
    const Vec d = to - from;
    const T l = detail::length(d);
    if (!(l > T(0))) return from;  // coincident: stays, the next pass separates them
    return from + (len / l) * d;
  }

  // Base to tip: joint i's rotor turned (smallest rotation) so its link points from p_i towards q_{i+1},
  // clamped into its limit cone; p_ becomes the resulting pose.
  void backward(const Vec& root) noexcept {
    const std::size_t n = size();
    p_[0] = root;
    for (std::size_t i = 0; i < n; ++i) {
      const Mot parent = i == 0 ? base_.mot() : Mot(frames_[i - 1] * links_[i - 1].mot());
      const Rot jr = joints_[i].rot();
      const Mot placed(parent * joints_[i].trs());  // the joint's origin, before its rotation
      const Rot w(placed[0], placed[1], placed[2], placed[3]);  // its rotation part
      if (len_[i] > T(0)) {
        // the link's direction in the joint's unrotated frame (rest) and now, in world axes
        const Vec rest_local = unit(link_vector(i));
        const Vec rest = rest_local.spin(w);
        const Vec now = rest_local.spin(Rot(w * jr));
        Vec want = q_[i + 1] - p_[i];
        const T wl = detail::length(want);
        want = wl > T(0) ? (T(1) / wl) * want : now;
        want = clamp_cone(want, rest, limits_[i]);
        const Rot turn = ::versor::geo::Gen::ratio(now, want);
        joints_[i].rot(Rot(Rot(~w * turn * w) * jr));
      }
      frames_[i] = world_of(i);
      p_[i + 1] = origin_of(i + 1 < n ? Mot(frames_[i] * links_[i].mot() * joints_[i + 1].trs())
                                      : Mot(frames_[i] * links_[i].mot()));
    }
  }
  // Joint i's link vector in its own (rotated) frame: from its origin to joint i + 1's origin (a joint's
  // offset counts as part of the link before it), or to the end effector.
  Vec link_vector(std::size_t i) const noexcept {
    return i + 1 < size() ? origin_of(Mot(links_[i].mot() * joints_[i + 1].trs())) : origin_of(links_[i].mot());
  }
  static Vec unit(const Vec& v) noexcept {
    const T l = detail::length(v);
    return l > T(0) ? (T(1) / l) * v : Vec(1, 0, 0);
  }
  // d turned towards r until it is at most `limit` radians from r.
  static Vec clamp_cone(const Vec& d, const Vec& r, T limit) noexcept {
    if (!(limit < T(3.14159265358979323846))) return d;
    const T c = detail::dot(d, r);
    if (c >= std::cos(limit)) return d;
    Vec side = d - c * r;
    const T sl = detail::length(side);
    if (!(sl > T(1e-300))) {  // d opposite r: any side; use a perpendicular of r
      side = detail::cross(r, std::abs(r[0]) < T(0.9) ? Vec(1, 0, 0) : Vec(0, 1, 0));
      side = unit(side);
    } else {
      side = (T(1) / sl) * side;
    }
    return std::cos(limit) * r + std::sin(limit) * side;
  }

  Frame<T> base_{};
  std::vector<Frame<T>> joints_, links_;
  std::vector<Mot> frames_;
  std::vector<T> limits_;
  std::vector<Vec> p_, q_;  // scratch of the solver, allocated here
  std::vector<T> len_;
  std::vector<Rot> best_;  // the best pose of a solve
};

}  // namespace versor::sim
